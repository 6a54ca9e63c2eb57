#pragma once
// Moves and endpoint checks of the grid planners (plan.h), and Moving AI
// scenario files.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/planner/occupancy_grid.h"

namespace cspace::planner {

enum class PlanStatus {
  kFound,
  kNoPath,
  kStartInCollision,
  kGoalInCollision,
  kOutOfBounds,
  kTimeout,
  kLimitExceeded
};

// "found", "no_path", "start_in_collision", "goal_in_collision", "out_of_bounds", "timeout",
// "limit_exceeded".
const char* PlanStatusName(PlanStatus status);

struct GridCell {
  int x = 0;
  int y = 0;
  friend bool operator==(const GridCell&, const GridCell&) = default;
};

// The 8 moves: 0-3 straight (cost 1), 4-7 diagonal (cost sqrt(2)).
inline constexpr int kMoveDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
inline constexpr int kMoveDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
inline constexpr double kSqrt2 = 1.4142135623730951;

// Whether move k from free cell (x, y) is allowed: the target is on the grid
// and free, and a diagonal move cuts no corner (both side cells free).
inline bool LegalMove(const OccupancyGrid& grid, int x, int y, int k) {
  const int nx = x + kMoveDx[k], ny = y + kMoveDy[k];
  if (!grid.Inside(nx, ny) || grid.Blocked(nx, ny)) return false;
  return k < 4 || (!grid.Blocked(nx, y) && !grid.Blocked(x, ny));
}

// The octile distance between cells: the 8-connected shortest path length on
// an empty grid, a consistent A* heuristic.
inline double Octile(GridCell a, GridCell b) {
  const int dx = a.x > b.x ? a.x - b.x : b.x - a.x, dy = a.y > b.y ? a.y - b.y : b.y - a.y;
  const int lo = dx < dy ? dx : dy, hi = dx < dy ? dy : dx;
  return hi - lo + kSqrt2 * lo;
}

// The cell of index i (the inverse of OccupancyGrid::Index).
inline GridCell CellAt(const OccupancyGrid& grid, std::size_t i) {
  return {static_cast<int>(i % grid.width()), static_cast<int>(i / grid.width())};
}

// Calls visit(index, cost) for every legal move from free cell c, in move
// order (straight moves cost 1, diagonal ones sqrt 2).
template <class Visit>
void ForEachGridMove(const OccupancyGrid& grid, GridCell c, Visit&& visit) {
  for (int k = 0; k < 8; ++k) {
    if (!LegalMove(grid, c.x, c.y, k)) continue;
    visit(static_cast<std::uint32_t>(grid.Index(c.x + kMoveDx[k], c.y + kMoveDy[k])),
          k >= 4 ? kSqrt2 : 1.0);
  }
}

// The statuses every grid search answers before searching: out_of_bounds,
// start_in_collision, goal_in_collision; nullopt when the search may start.
std::optional<PlanStatus> CheckEndpoints(const OccupancyGrid& grid, GridCell start, GridCell goal);

// One line of a Moving AI scenario file.
struct Scenario {
  int bucket = 0;
  std::string map;
  int width = 0, height = 0;
  GridCell start, goal;
  double optimal = 0.0;
};

// Parses "version 1" and then lines "bucket map width height sx sy gx gy
// optimal". Errors: kMalformedText naming the 1-based line (Error::line).
geometry::Result<std::vector<Scenario>> ParseScenarios(std::string_view text);

}  // namespace cspace::planner
