#include "cspace/planner/grid_theta_star.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cspace::planner {
namespace {

// floor(n / d) and ceil(n / d) for d > 0.
std::int64_t FloorDiv(std::int64_t n, std::int64_t d) {
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}
std::int64_t CeilDiv(std::int64_t n, std::int64_t d) { return -FloorDiv(-n, d); }

bool Free(const OccupancyGrid& g, std::int64_t x, std::int64_t y) {
  return x >= 0 && y >= 0 && x < g.width() && y < g.height() &&
         !g.Blocked(static_cast<int>(x), static_cast<int>(y));
}

}  // namespace

bool GridLineOfSight(const OccupancyGrid& grid, GridCell a, GridCell b) {
  if (a.x > b.x) std::swap(a, b);
  // Doubled coordinates: centre of cell i is 2i + 1; cell i spans [2i, 2i + 2].
  const std::int64_t x0 = 2 * a.x + 1, y0 = 2 * a.y + 1, x1 = 2 * b.x + 1, y1 = 2 * b.y + 1;
  const std::int64_t dx = x1 - x0, dy = y1 - y0;
  if (dx == 0) {
    for (int y = std::min(a.y, b.y); y <= std::max(a.y, b.y); ++y) {
      if (!Free(grid, a.x, y)) return false;
    }
    return true;
  }
  for (std::int64_t col = a.x; col <= b.x; ++col) {
    // The part of the segment with x in [2 col, 2 col + 2], as y * dx numerators.
    const std::int64_t xa = std::max(2 * col, x0), xb = std::min(2 * col + 2, x1);
    const std::int64_t ya = y0 * dx + (xa - x0) * dy, yb = y0 * dx + (xb - x0) * dy;
    const std::int64_t lo = std::min(ya, yb), hi = std::max(ya, yb);
    // Rows r with [2r, 2r + 2] meeting [lo / dx, hi / dx] (closed).
    const std::int64_t r0 = CeilDiv(lo - 2 * dx, 2 * dx), r1 = FloorDiv(hi, 2 * dx);
    for (std::int64_t r = r0; r <= r1; ++r) {
      if (!Free(grid, col, r)) return false;
    }
  }
  return true;
}

}  // namespace cspace::planner
