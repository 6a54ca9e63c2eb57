#pragma once
// Line of sight on occupancy grids (the any-angle search of plan.h).

#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

// Whether the segment between the centres of cells a and b meets no blocked
// cell: every cell whose closed unit square the segment touches must be free
// and inside the grid (so the segment never grazes a blocked corner). Exact:
// centres are half-integers, so the supercover is computed in doubled
// integer coordinates. O(cells crossed).
bool GridLineOfSight(const OccupancyGrid& grid, GridCell a, GridCell b);

}  // namespace cspace::planner
