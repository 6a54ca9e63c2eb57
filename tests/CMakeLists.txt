# Fast suites first; ctest runs them in this order when run serially.
function(cspace_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main cspace_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

# A throwaway PostgreSQL cluster for the suites that run against it as well as
# SQLite (fixture `postgres`: started afresh before them, stopped after).
set(CSPACE_PG_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/pg-throwaway.sh)
set(CSPACE_PG_DIR ${CMAKE_CURRENT_BINARY_DIR}/postgres)
add_test(NAME Postgres.Start COMMAND ${CSPACE_PG_SCRIPT} reset ${CSPACE_PG_DIR})
add_test(NAME Postgres.Stop COMMAND ${CSPACE_PG_SCRIPT} stop ${CSPACE_PG_DIR})
set_tests_properties(Postgres.Start PROPERTIES FIXTURES_SETUP postgres TIMEOUT 120)
set_tests_properties(Postgres.Stop PROPERTIES FIXTURES_CLEANUP postgres TIMEOUT 120)

# cspace_test whose tests need the cluster.
function(cspace_postgres_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main cspace_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)  # postgres_db.h
  target_compile_definitions(${name} PRIVATE CSPACE_PG_SCRIPT="${CSPACE_PG_SCRIPT}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600
    FIXTURES_REQUIRED postgres ENVIRONMENT CSPACE_TEST_POSTGRES_DIR=${CSPACE_PG_DIR})
endfunction()

cspace_test(geometry_test
  geometry/predicates_2d_test.cpp
  geometry/validate_2d_test.cpp
  geometry/transform_2d_test.cpp
  geometry/convex_sum_2d_test.cpp
  geometry/minkowski_sum_2d_test.cpp
  geometry/minkowski_sum_3d_test.cpp
  geometry/cspace_test.cpp
  geometry/rounded_shape_2d_test.cpp
  geometry/internals_test.cpp
  geometry/helper_threads_test.cpp
  geometry/implicit_solid_test.cpp
  geometry/volume_translation_test.cpp
  geometry/chebyshev_test.cpp
  geometry/grid_mesh_test.cpp
  geometry/normal_matching_test.cpp
  geometry/sylvester_resultant_test.cpp
  geometry/bspline_2d_test.cpp
  geometry/curve_convolution_2d_test.cpp
  geometry/curved_polygon_2d_test.cpp
)
target_link_libraries(geometry_test PRIVATE cspace::geometry cspace_testsupport)
# Internals tested through their own headers (arrangement, winding trim, sphere predicates, overlay).
target_include_directories(geometry_test PRIVATE ${PROJECT_SOURCE_DIR}/geometry/src)

cspace_test(planner_test planner/occupancy_grid_test.cpp planner/grid_astar_test.cpp planner/rasterize_2d_test.cpp
  planner/grid_theta_star_test.cpp planner/voxel_3d_test.cpp planner/point_query_2d_test.cpp
  planner/point_query_3d_test.cpp planner/free_space_2d_test.cpp planner/shortest_path_2d_test.cpp
  planner/plan_se2_test.cpp planner/ros_map_test.cpp planner/grid_plan_test.cpp planner/grid_exact_test.cpp
  planner/mutual_tangents_2d_test.cpp)
target_link_libraries(planner_test PRIVATE cspace::planner cspace_testsupport)
# The mutual tangent filter is tested through its own header.
target_include_directories(planner_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
target_compile_definitions(planner_test PRIVATE CSPACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

cspace_test(geometry_oracle_test geometry/convex_sum_cgal_test.cpp geometry/minkowski_sum_cgal_test.cpp
  geometry/predicates_cgal_test.cpp geometry/convex_hull_3d_cgal_test.cpp
  geometry/minkowski_sum_3d_cgal_test.cpp geometry/convex_obstacle_3d_cgal_test.cpp
  geometry/rounded_shape_cgal_test.cpp geometry/segment_box_cgal_test.cpp planner/plan_se2_oracle_test.cpp
  planner/grid_sight_oracle_test.cpp)
target_link_libraries(geometry_oracle_test PRIVATE cspace::planner cspace_testsupport cspace_cgal_oracle)
target_compile_definitions(geometry_oracle_test PRIVATE CSPACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

cspace_test(server_api_test server/api_test.cpp server/api_3d_test.cpp server/contract_test.cpp
  server/far_scene_test.cpp server/admission_test.cpp server/cspace_cache_test.cpp
  server/json_document_test.cpp server/curved_api_test.cpp server/se2_api_test.cpp
  server/grid_api_test.cpp)
target_link_libraries(server_api_test PRIVATE cspace::server cspace_schema_check cspace_testsupport)
# Internals tested through their own headers.
target_include_directories(server_api_test PRIVATE ${PROJECT_SOURCE_DIR}/server/src)
target_compile_definitions(server_api_test PRIVATE
  CSPACE_PROTO_DIR="${PROJECT_SOURCE_DIR}/proto"
  CSPACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

cspace_test(server_e2e_test server/http_e2e_test.cpp server/server_process.cpp)
target_link_libraries(server_e2e_test PRIVATE cspace::server PkgConfig::HTTPLIB)
target_include_directories(server_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)  # test_files.h
target_compile_definitions(server_e2e_test PRIVATE
  CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>"
  CSPACE_CLI_BIN="$<TARGET_FILE:cspace>"
  CSPACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(server_e2e_test cspace-server cspace)

# The scene stores' semantics, SQLite and PostgreSQL alike.
cspace_postgres_test(server_store_test server/scene_store_test.cpp)
target_link_libraries(server_store_test PRIVATE cspace::server)

cspace_postgres_test(server_scenes_test server/scenes_e2e_test.cpp server/bad_input_e2e_test.cpp
  server/web_e2e_test.cpp server/disconnect_e2e_test.cpp server/server_process.cpp)
target_link_libraries(server_scenes_test PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  cspace_testsupport)
target_compile_definitions(server_scenes_test PRIVATE CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>")
add_dependencies(server_scenes_test cspace-server)

# The regression corpus (tests/data/regressions/*.json) against the real server.
cspace_test(server_regression_test server/regression_e2e_test.cpp server/server_process.cpp)
target_link_libraries(server_regression_test PRIVATE cspace::geometry PkgConfig::HTTPLIB
  nlohmann_json::nlohmann_json)
target_compile_definitions(server_regression_test PRIVATE
  CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>"
  CSPACE_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/regressions")
add_dependencies(server_regression_test cspace-server)

# The golden corpus (tests/data/golden): every route's answers, byte for byte, as recorded.
cspace_test(server_golden_test server/golden_e2e_test.cpp server/server_process.cpp)
target_link_libraries(server_golden_test PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(server_golden_test PRIVATE
  CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>"
  CSPACE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/golden")
add_dependencies(server_golden_test cspace-server)
# One test per case: relink (and so list the cases again) when the cases change.
set_property(TARGET server_golden_test APPEND PROPERTY
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/golden/cases.json)

# Hostile clients: many computations at once, idle connections, token edge cases.
cspace_test(server_overload_test server/overload_e2e_test.cpp server/server_process.cpp)
target_link_libraries(server_overload_test PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  cspace_testsupport)
target_compile_definitions(server_overload_test PRIVATE CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>")
add_dependencies(server_overload_test cspace-server)

# Faults at the edges: storage errors, full disk, bad data directories, other sites' pages.
cspace_test(server_faults_test server/faults_e2e_test.cpp server/server_process.cpp)
target_link_libraries(server_faults_test PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(server_faults_test PRIVATE
  CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>"
  CSPACE_FAULT_SHIM="$<TARGET_FILE:cspace_fault_shim>")
add_dependencies(server_faults_test cspace-server cspace_fault_shim)

# The installed package: find_package(cspace) from a project outside this tree.
# Not in the sanitizer build (its static libraries need the sanitizer runtime).
if(NOT CSPACE_SANITIZE)
  add_test(NAME InstalledPackage.ConsumerBuildsAndRuns
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(InstalledPackage.ConsumerBuildsAndRuns PROPERTIES TIMEOUT 600)
endif()

# The Python client (clients/python) against the real server, with pytest.
# Debian's interpreter: install-deps installs python3-pytest and python3-numpy for it.
find_program(CSPACE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME PythonClient.Pytest
  COMMAND ${CSPACE_PYTHON3} -m pytest -q -p no:cacheprovider
    ${PROJECT_SOURCE_DIR}/clients/python/tests)
set_tests_properties(PythonClient.Pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
  "CSPACE_SERVER_BIN=$<TARGET_FILE:cspace-server>;CSPACE_FAULT_SHIM=$<TARGET_FILE:cspace_fault_shim>;PYTHONDONTWRITEBYTECODE=1")

# Replicas behind HAProxy on one PostgreSQL store (scripts/cluster.sh), with pytest:
# write through one and read through the other, 16 conditional writers, a
# replica killed mid-load, PostgreSQL restarted under load.
add_test(NAME Cluster.Pytest
  COMMAND ${CSPACE_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/cluster)
set_tests_properties(Cluster.Pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
  "CSPACE_SERVER_BIN=$<TARGET_FILE:cspace-server>;PYTHONDONTWRITEBYTECODE=1")

# The OMPL adapter, when OMPL is installed (ompl/CMakeLists.txt).
if(TARGET cspace_ompl)
  cspace_test(ompl_adapter_test ompl/ompl_adapter_test.cpp ompl/ompl_se2_test.cpp)
  target_link_libraries(ompl_adapter_test PRIVATE cspace_ompl cspace_testsupport cspace_cgal_oracle)
endif()
if(TARGET cspace-ompl-demo)
  # The demo on a small room: three planners, each path exactly free.
  add_test(NAME OmplDemo.RoomPathsAreExactlyFree
    COMMAND cspace-ompl-demo ${CMAKE_CURRENT_SOURCE_DIR}/data/plan2d_room.json --time 0.2)
  set_tests_properties(OmplDemo.RoomPathsAreExactlyFree PROPERTIES
    PASS_REGULAR_EXPRESSION "RRTConnect[^\n]*exactly free: yes.*RRT\\*[^\n]*exactly free: yes.*any-angle[^\n]*exactly free: yes.*exact \\(shortest\\)[^\n]*exactly free: yes"
    FAIL_REGULAR_EXPRESSION "exactly free: NO;no path")
endif()
