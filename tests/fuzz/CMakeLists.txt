# libFuzzer targets (clang only: configure with CMAKE_CXX_COMPILER=clang++-15
# and CSPACE_FUZZ=ON; `make fuzz` does). Everything is built with ASan and
# UBSan (CSPACE_SANITIZE) and coverage instrumentation.
function(cspace_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE cspace_warnings)
endfunction()

cspace_fuzzer(fuzz_api fuzz_api.cpp)
target_link_libraries(fuzz_api PRIVATE cspace::server)
cspace_fuzzer(fuzz_polygon_sum fuzz_polygon_sum.cpp)
target_link_libraries(fuzz_polygon_sum PRIVATE cspace::geometry)
cspace_fuzzer(fuzz_polytope_sum fuzz_polytope_sum.cpp)
target_link_libraries(fuzz_polytope_sum PRIVATE cspace::geometry)
cspace_fuzzer(fuzz_readers fuzz_readers.cpp)
target_link_libraries(fuzz_readers PRIVATE cspace::planner)
cspace_fuzzer(fuzz_document fuzz_document.cpp)
target_include_directories(fuzz_document PRIVATE ${PROJECT_SOURCE_DIR}/server/src)
target_link_libraries(fuzz_document PRIVATE cspace::server)
