#include "cspace/planner/grid_astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cspace/planner/grid_theta_star.h"
#include "cspace/planner/plan.h"
#include "graph_search.h"

namespace cspace::planner {
namespace {

double Dist(GridCell a, GridCell b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

}  // namespace

const char* SearchName(Search search) {
  switch (search) {
    case Search::kAStar:
      return "astar";
    case Search::kAnyAngle:
      return "any_angle";
    case Search::kExact:
      return "exact";
  }
  return "unknown";
}

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kGoalInCollision:
      return "goal_in_collision";
    case PlanStatus::kOutOfBounds:
      return "out_of_bounds";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kLimitExceeded:
      return "limit_exceeded";
  }
  return "unknown";
}

std::optional<PlanStatus> CheckEndpoints(const OccupancyGrid& grid, GridCell start, GridCell goal) {
  if (!grid.Inside(start.x, start.y) || !grid.Inside(goal.x, goal.y)) {
    return PlanStatus::kOutOfBounds;
  }
  if (grid.Blocked(start.x, start.y)) return PlanStatus::kStartInCollision;
  if (grid.Blocked(goal.x, goal.y)) return PlanStatus::kGoalInCollision;
  return std::nullopt;
}

GridPlan Plan(const OccupancyGrid& grid, const PlanQuery<GridCell>& q) {
  if (auto status = CheckEndpoints(grid, q.start, q.goal)) {
    GridPlan out;
    out.status = *status;
    out.cells = std::size_t(grid.width()) * grid.height();
    return out;
  }
  auto cell = [&grid](std::uint32_t c) { return CellAt(grid, c); };
  return detail::ToGridPlan(
      grid,
      detail::RunSearch(
          q.search, std::size_t(grid.width()) * grid.height(),
          static_cast<std::uint32_t>(grid.Index(q.start.x, q.start.y)),
          static_cast<std::uint32_t>(grid.Index(q.goal.x, q.goal.y)),
          [&](std::uint32_t c, auto&& visit) { ForEachGridMove(grid, cell(c), visit); },
          [&](std::uint32_t c) { return Octile(cell(c), q.goal); },
          [&](std::uint32_t a, std::uint32_t b) { return Dist(cell(a), cell(b)); },
          [&](std::uint32_t a, std::uint32_t b) { return GridLineOfSight(grid, cell(a), cell(b)); },
          q.deadline));
}

geometry::Result<std::vector<Scenario>> ParseScenarios(std::string_view text) {
  std::vector<Scenario> out;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (number == 1 && line.rfind("version", 0) == 0) continue;
    std::istringstream fields(line);
    Scenario s;
    if (!(fields >> s.bucket >> s.map >> s.width >> s.height >> s.start.x >> s.start.y >>
          s.goal.x >> s.goal.y >> s.optimal)) {
      return geometry::Error{
          geometry::Status::kMalformedText,
          "expected \"bucket map width height start_x start_y goal_x goal_y optimal\"",
          {},
          geometry::Limit::kNone,
          number};
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace cspace::planner
