#pragma once
// Any-angle planning on occupancy grids.

#include "cspace/geometry/deadline.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

// Whether the segment between the centres of cells a and b meets no blocked
// cell: every cell whose closed unit square the segment touches must be free
// and inside the grid (so the segment never grazes a blocked corner). Exact:
// centres are half-integers, so the supercover is computed in doubled
// integer coordinates. O(cells crossed).
bool GridLineOfSight(const OccupancyGrid& grid, GridCell a, GridCell b);

// Lazy Theta* (Nash, Koenig & Tovey, AAAI 2010) on the 8-connected grid of
// GridAStar (same legal moves as fallback) with GridLineOfSight: the path is
// the list of turning cells, its length the Euclidean length between their
// centres, never longer than the 8-connected optimum. Statuses as GridAStar.
GridPlan GridAnyAngle(const OccupancyGrid& grid, GridCell start, GridCell goal,
                      const geometry::Deadline& deadline = {});

}  // namespace cspace::planner
