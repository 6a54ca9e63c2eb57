# cspace-bench: not part of ctest. Each benchmark runs our code and the
# baseline in the same run, checks that they agree and prints the ratio.
add_executable(cspace-bench bench_main.cpp minkowski2d_convex_bench.cpp
                            minkowski2d_bench.cpp minkowski3d_bench.cpp plan_bench.cpp
                            plan3d_bench.cpp query_bench.cpp curved_bench.cpp curve_methods_bench.cpp grid_bench.cpp
                            grid_exact_bench.cpp)
target_link_libraries(cspace-bench PRIVATE cspace::geometry cspace::planner cspace::server cspace_testsupport cspace_cgal_oracle
                                           cspace_warnings)
# curved runs Clipper 6.4's round offset (libpolyclipping-dev) as a baseline.
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
target_link_libraries(cspace-bench PRIVATE PkgConfig::POLYCLIPPING)
# e2e runs the real server (built first) and talks to it over loopback.
target_sources(cspace-bench PRIVATE e2e_bench.cpp ${PROJECT_SOURCE_DIR}/tests/server/server_process.cpp)
target_include_directories(cspace-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/server)
target_link_libraries(cspace-bench PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(cspace-bench PRIVATE CSPACE_SERVER_BIN="$<TARGET_FILE:cspace-server>"
                                                CSPACE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(cspace-bench cspace-server)
# plan2d-exact runs OMPL's RRTConnect on our exact checkers beside our exact
# search, se2 RRTConnect over SE(2) beside our layered planner: built when
# the OMPL adapter is.
if(TARGET cspace_ompl)
  target_sources(cspace-bench PRIVATE plan2d_exact_bench.cpp se2_bench.cpp)
  target_link_libraries(cspace-bench PRIVATE cspace_ompl)
  target_compile_definitions(cspace-bench PRIVATE CSPACE_BENCH_OMPL=1)
endif()
