add_library(cspace_geometry
  src/predicates_2d.cpp
  src/ring_sweep_2d.cpp
  src/validate_2d.cpp
  src/transform_2d.cpp
  src/convex_sum_2d.cpp
  src/convolution_2d.cpp
  src/interior_prune_2d.cpp
  src/segment_arrangement_2d.cpp
  src/winding_trim.cpp
  src/minkowski_sum_2d.cpp
  src/measure_2d.cpp
  src/ring_cleanup_2d.cpp
  src/status.cpp
  src/precision.cpp
  src/sphere_predicates.cpp
  src/convex_mesh.cpp
  src/slope_diagram_overlay.cpp
  src/minkowski_sum_3d.cpp
  src/polytope_3d.cpp
  src/convex_hull_3d.cpp
  src/helper_threads.cpp
  src/validate_3d.cpp
  src/predicates_3d.cpp
  src/convex_obstacle_3d.cpp
  src/convex_hull_2d.cpp
  src/rounded_shape_2d.cpp
  src/cspace_2d.cpp
  src/bucket_grid_2d.cpp
  src/cspace_se2.cpp
  src/cspace_3d.cpp
  src/bit_grid.cpp
  src/implicit_solid.cpp
  src/periodic_families.cpp
  src/rasterize_implicit.cpp
  src/volume_translation.cpp
  src/chebyshev.cpp
  src/grid_mesh.cpp
  src/normal_matching.cpp
  src/sylvester_resultant.cpp
  src/bspline_2d.cpp
  src/compatible_subdivision_2d.cpp
  src/curve_convolution_2d.cpp
  src/curved_polygon_2d.cpp
  src/offset_pieces_2d.cpp
)
add_library(cspace::geometry ALIAS cspace_geometry)
set_target_properties(cspace_geometry PROPERTIES EXPORT_NAME geometry)
target_include_directories(cspace_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(cspace_geometry PUBLIC cxx_std_20)
target_link_libraries(cspace_geometry PRIVATE CGAL::CGAL $<BUILD_INTERFACE:cspace_warnings>)
if(CSPACE_ENABLE_ASSERTS)
  target_compile_definitions(cspace_geometry PUBLIC CSPACE_ENABLE_ASSERTS=1)
endif()
