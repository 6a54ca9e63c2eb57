# Shared by the tests and cspace-bench.
add_library(cspace_testsupport random_polygons.cpp random_polytopes.cpp polytope_checks.cpp
  clearance_oracle.cpp seed_curves.cpp)
target_include_directories(cspace_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cspace_testsupport PUBLIC cspace::geometry PRIVATE cspace_warnings)

# CGAL as the independent exact oracle; its heavy headers stay in this one file.
add_library(cspace_cgal_oracle cgal_oracle.cpp cgal_oracle_3d.cpp cgal_offset_oracle.cpp)
target_include_directories(cspace_cgal_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cspace_cgal_oracle PUBLIC cspace::geometry PRIVATE CGAL::CGAL)

# Checks JSON documents against the schemas in proto/ (tests only).
add_library(cspace_schema_check json_schema_check.cpp)
target_include_directories(cspace_schema_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cspace_schema_check PUBLIC nlohmann_json::nlohmann_json PRIVATE cspace_warnings)

# LD_PRELOAD shim that fails the scene database's writes on demand (fault tests).
add_library(cspace_fault_shim MODULE fault_shim.cpp)
target_link_libraries(cspace_fault_shim PRIVATE ${CMAKE_DL_LIBS})
# Sanitizer runtimes must not be linked into a preloaded shim.
target_compile_options(cspace_fault_shim PRIVATE -fno-sanitize=all)
target_link_options(cspace_fault_shim PRIVATE -fno-sanitize=all)
if(CSPACE_SANITIZE)
  # CGAL's arrangement iterators downcast between its own node types
  # (Arrangement_2_iterators.h), which UBSan's vptr check reports; the oracle
  # is CGAL's code, not ours, so that one check is off for its two files.
  target_compile_options(cspace_cgal_oracle PRIVATE -fno-sanitize=vptr)
endif()
