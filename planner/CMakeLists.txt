# The planner has no sources yet (issue 5 brings the grid planners). The target
# exists so the module layering server -> planner -> geometry is fixed now.
add_library(cspace_planner INTERFACE)
add_library(cspace::planner ALIAS cspace_planner)
target_link_libraries(cspace_planner INTERFACE cspace::geometry)
