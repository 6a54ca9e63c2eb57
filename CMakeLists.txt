cmake_minimum_required(VERSION 3.25)
project(cspace VERSION 0.1.0 LANGUAGES CXX)

option(CSPACE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CSPACE_BUILD_BENCH "Build cspace-bench" ON)
option(CSPACE_ENABLE_ASSERTS "Enable CSPACE_ASSERT debug assertions" ON)
option(CSPACE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSPACE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies CSPACE_SANITIZE)" OFF)
option(CSPACE_WERROR "Treat warnings as errors when cspace is the top-level project" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(CSPACE_FUZZ)
  set(CSPACE_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CSPACE_SANITIZE)
  # Any undefined behaviour aborts the test that met it (no recovery).
  # GCC 12's -Wmaybe-uninitialized misfires inside <regex> and <functional>
  # once instrumented; the sanitizers themselves report real uninitialised use.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own targets only; -Werror only when we are the top-level project.
add_library(cspace_warnings INTERFACE)
target_compile_options(cspace_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(PROJECT_IS_TOP_LEVEL AND CSPACE_WERROR)
  target_compile_options(cspace_warnings INTERFACE -Werror)
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
find_package(flann REQUIRED)
find_package(SQLite3 REQUIRED)
# libpq for the shared scene store (--store postgresql://...). Debian's
# libpq-dev has a .pc file; CMake's FindPostgreSQL also wants the server's headers.
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)

add_subdirectory(geometry)
add_subdirectory(planner)
add_subdirectory(server)
add_subdirectory(ompl)

# `cmake --install` gives find_package(cspace) with cspace::geometry and
# cspace::planner (static libraries; their private dependencies are found again
# by cspaceConfig.cmake). The server is an application, not installed as a library.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS cspace_geometry cspace_planner EXPORT cspaceTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY geometry/include/cspace/geometry planner/include/cspace/planner
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cspace)
install(EXPORT cspaceTargets NAMESPACE cspace:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cspace)
configure_package_config_file(cmake/cspaceConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cspaceConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cspace)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cspaceConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cspaceConfig.cmake ${PROJECT_BINARY_DIR}/cspaceConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cspace)
install(TARGETS cspace-server cspace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(CSPACE_BUILD_TESTS OR CSPACE_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(CSPACE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(CSPACE_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
if(CSPACE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
