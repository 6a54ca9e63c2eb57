#pragma once
// Internal: how the planners over C-obstacle grids (plan.h, plan_se2.h) find
// an endpoint's cell and join an endpoint whose cell the conservative grid
// blocks to the free cells near it.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "cspace/geometry/index_math.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/rasterize_2d.h"

namespace cspace::planner::detail {

// The cell of p; -1 or the width/height when p is outside the frame.
inline GridCell CellOf(const GridFrame& f, const geometry::Point2& p) {
  return {geometry::FloorIndex((p.x - f.origin.x) / f.resolution, -1, f.width),
          geometry::FloorIndex((p.y - f.origin.y) / f.resolution, -1, f.height)};
}

inline bool InFrame(const GridFrame& f, GridCell c) {
  return c.x >= 0 && c.y >= 0 && c.x < f.width && c.y < f.height;
}

// A free endpoint joined to the grid: the free cells whose centres it sees
// (in index order), all within `radius` cells of its own.
struct Join {
  std::vector<std::uint32_t> cells;
  int radius = 0;
};

// The join of an endpoint in cell `at` for the smallest radius of 1, 2, 4,
// 8, 16 that has any free cell whose centre sees(centre) holds for; each
// ring of cells is looked through once. No cells when none has.
template <class Sees>
Join JoinCells(const OccupancyGrid& grid, const GridFrame& f, GridCell at, Sees&& sees) {
  Join join;
  for (int inner = 0, radius = 1; radius <= 16; inner = radius, radius *= 2) {
    for (int y = at.y - radius; y <= at.y + radius; ++y) {
      for (int x = at.x - radius; x <= at.x + radius; ++x) {
        if (std::max(std::abs(x - at.x), std::abs(y - at.y)) <= inner) continue;  // seen
        if (grid.Inside(x, y) && !grid.Blocked(x, y) && sees(f.Center(x, y))) {
          join.cells.push_back(static_cast<std::uint32_t>(grid.Index(x, y)));
        }
      }
    }
    if (!join.cells.empty()) {
      join.radius = radius;
      return join;
    }
  }
  return join;
}

}  // namespace cspace::planner::detail
