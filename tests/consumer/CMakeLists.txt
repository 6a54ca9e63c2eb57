# A project outside this tree that uses the installed cspace libraries, as a
# library user would (tests/CMakeLists.txt configures, builds and runs it
# against a `cmake --install` of this build).
cmake_minimum_required(VERSION 3.25)
project(cspace_consumer LANGUAGES CXX)
find_package(cspace 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cspace::geometry cspace::planner)
