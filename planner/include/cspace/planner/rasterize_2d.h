#pragma once
// Conservative rasterization of C-obstacles and planning on the result.

#include <cstddef>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

// Cell (i, j) of the grid is the closed square [x0 + i r, x0 + (i+1) r] x
// [y0 + j r, y0 + (j+1) r]; row j of the OccupancyGrid is y index j.
struct GridFrame {
  geometry::Point2 origin;  // (x0, y0)
  double resolution = 1.0;
  int width = 0;
  int height = 0;
  geometry::Point2 Center(int i, int j) const {
    return {origin.x + (i + 0.5) * resolution, origin.y + (j + 0.5) * resolution};
  }
};

// Blocks every cell whose closed square meets a polygon (closed, holes
// excluded): the cells an edge comes near (within a margin of 1e-7 cells,
// far above the rounding of the cell bounds) and the cells whose centre is
// inside. Never misses a cell that meets a polygon; may block a few that only
// come within the margin. O(cells + sum of edge lengths in cells).
OccupancyGrid RasterizeConservative(const geometry::PolygonSet& polygons, const GridFrame& frame);

struct PathPlan {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<geometry::Point2> path;  // start, cell centres, goal
  double length = 0.0;
  std::size_t expanded = 0;
  std::size_t cells = 0;
};

// 8-connected A* (GridAStar) between the cells of start and goal on a
// conservative grid of the C-obstacles, then the polyline start -> cell
// centres -> goal. Every segment is checked against the exact C-obstacles
// (segment versus closed polygon with exact predicates; touching counts as
// collision) before it is returned. start_in_collision / goal_in_collision
// when the point lies in a C-obstacle or its cell is blocked; out_of_bounds
// outside the frame.
PathPlan PlanOnCspaceGrid(const geometry::PolygonSet& c_obstacles, const OccupancyGrid& grid,
                          const GridFrame& frame, geometry::Point2 start, geometry::Point2 goal,
                          const geometry::Deadline& deadline);

// Any-angle planning on the same grid: Lazy Theta* (Nash, Koenig & Tovey,
// AAAI 2010) whose line of sight is exact against the C-obstacle polygons:
// a segment from a free point is visible when it meets no C-obstacle edge
// (exact segment predicates; edges are bucketed by grid cell). Links that
// fail the check fall back to grid moves between free cells. Returns paths
// through C-obstacle corners' neighbourhood, not along cell centres; every
// segment is re-checked exactly like PlanOnCspaceGrid's.
PathPlan PlanAnyAngle(const geometry::PolygonSet& c_obstacles, const OccupancyGrid& grid,
                      const GridFrame& frame, geometry::Point2 start, geometry::Point2 goal,
                      const geometry::Deadline& deadline);

// Whether the closed segment pq meets any polygon of the set (closed). Exact.
bool SegmentHitsPolygons(const geometry::Point2& p, const geometry::Point2& q,
                         const geometry::PolygonSet& set);

}  // namespace cspace::planner
