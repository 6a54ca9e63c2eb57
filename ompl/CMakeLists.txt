# The OMPL adapter (issue 15): OMPL's validity checker and motion validator
# over our exact 2D C-space, and cspace-ompl-demo. Built when OMPL is found
# (install-deps installs libompl-dev); everything else builds without it.
find_package(ompl QUIET)
if(NOT OMPL_FOUND)
  message(STATUS "OMPL not found: the OMPL adapter is not built")
  return()
endif()

# OMPL_LIBRARIES also names Boost's development libraries, which Debian's
# libompl-dev does not pull in; libompl.so itself carries its Boost runtime.
find_library(CSPACE_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)

add_library(cspace_ompl src/validity_2d.cpp src/validity_se2.cpp)
add_library(cspace::ompl ALIAS cspace_ompl)
target_include_directories(cspace_ompl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(cspace_ompl SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(cspace_ompl PUBLIC cspace::planner ${CSPACE_OMPL_LIBRARY}
  PRIVATE cspace_warnings)

add_executable(cspace-ompl-demo src/ompl_demo_main.cpp)
target_link_libraries(cspace-ompl-demo PRIVATE cspace_ompl cspace::server PkgConfig::HTTPLIB
  cspace_warnings)
