add_library(cspace_planner
  src/occupancy_grid.cpp
  src/ros_map.cpp
  src/grid_astar.cpp
  src/grid_theta_star.cpp
  src/grid_polygons.cpp
  src/grid_shortest.cpp
  src/free_space_2d.cpp
  src/rasterize_2d.cpp
  src/plan_se2.cpp
  src/plan_se2_grid.cpp
  src/shortest_path_2d.cpp
  src/mutual_tangents_2d.cpp
  src/edge_index_2d.cpp
  src/voxel_3d.cpp
  src/grid_sight_3d.cpp
  src/point_query_2d.cpp
  src/point_query_3d.cpp
)
add_library(cspace::planner ALIAS cspace_planner)
set_target_properties(cspace_planner PROPERTIES EXPORT_NAME planner)
target_include_directories(cspace_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(cspace_planner PUBLIC cxx_std_20)
target_link_libraries(cspace_planner PUBLIC cspace::geometry
  PRIVATE flann::flann_cpp Threads::Threads $<BUILD_INTERFACE:cspace_warnings>)
