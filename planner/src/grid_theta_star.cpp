#include "cspace/planner/grid_theta_star.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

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

double Dist(GridCell a, GridCell b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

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

GridPlan GridAnyAngle(const OccupancyGrid& grid, GridCell start, GridCell goal,
                      const geometry::Deadline& deadline) {
  GridPlan plan;
  if (!grid.Inside(start.x, start.y) || !grid.Inside(goal.x, goal.y)) {
    plan.status = PlanStatus::kOutOfBounds;
    return plan;
  }
  if (grid.Blocked(start.x, start.y)) {
    plan.status = PlanStatus::kStartInCollision;
    return plan;
  }
  if (grid.Blocked(goal.x, goal.y)) {
    plan.status = PlanStatus::kGoalInCollision;
    return plan;
  }
  const int w = grid.width();
  const std::size_t n = std::size_t(w) * grid.height();
  auto cell = [w](std::uint32_t c) {
    return GridCell{static_cast<int>(c % w), static_cast<int>(c / w)};
  };
  std::vector<double> gc(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(n, UINT32_MAX);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto si = static_cast<std::uint32_t>(grid.Index(start.x, start.y));
  const auto gi = static_cast<std::uint32_t>(grid.Index(goal.x, goal.y));
  gc[si] = 0;
  parent[si] = si;
  open.push({Dist(start, goal), si});
  while (!open.empty()) {
    const auto [fv, c] = open.top();
    open.pop();
    if (closed[c]) continue;
    const GridCell here = cell(c);
    // Lazy Theta*: verify the assumed parent link, else take the best closed neighbour.
    if (parent[c] != c && !GridLineOfSight(grid, cell(parent[c]), here)) {
      gc[c] = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 8; ++k) {
        if (!LegalMove(grid, here.x, here.y, k)) continue;
        const GridCell nb{here.x + kMoveDx[k], here.y + kMoveDy[k]};
        const auto nbi = static_cast<std::uint32_t>(grid.Index(nb.x, nb.y));
        if (closed[nbi] && gc[nbi] + Dist(nb, here) < gc[c]) {
          gc[c] = gc[nbi] + Dist(nb, here);
          parent[c] = nbi;
        }
      }
    }
    closed[c] = 1;
    if ((++plan.expanded & 4095) == 0 && deadline.Expired()) {
      plan.status = PlanStatus::kTimeout;
      return plan;
    }
    if (c == gi) break;
    for (int k = 0; k < 8; ++k) {
      if (!LegalMove(grid, here.x, here.y, k)) continue;
      const GridCell nb{here.x + kMoveDx[k], here.y + kMoveDy[k]};
      const auto nbi = static_cast<std::uint32_t>(grid.Index(nb.x, nb.y));
      if (closed[nbi]) continue;
      const std::uint32_t p = parent[c];
      const double cand = gc[p] + Dist(cell(p), nb);
      if (cand < gc[nbi]) {
        gc[nbi] = cand;
        parent[nbi] = p;
        open.push({cand + Dist(nb, goal), nbi});
      }
    }
  }
  if (!closed[gi]) {
    plan.status = PlanStatus::kNoPath;
    return plan;
  }
  plan.status = PlanStatus::kFound;
  plan.length = gc[gi];
  for (std::uint32_t c = gi;; c = parent[c]) {
    plan.path.push_back(cell(c));
    if (c == si) break;
  }
  std::reverse(plan.path.begin(), plan.path.end());
  return plan;
}

}  // namespace cspace::planner
