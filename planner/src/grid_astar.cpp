#include "cspace/planner/grid_astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace cspace::planner {
namespace {

double Octile(GridCell a, GridCell b) {
  const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  return std::max(dx, dy) - std::min(dx, dy) + kSqrt2 * std::min(dx, dy);
}

struct Open {
  double f;
  double g;
  uint32_t cell;
  bool operator<(const Open& o) const { return f > o.f || (f == o.f && g < o.g); }  // min-heap on f
};

}  // namespace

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
  }
  return "unknown";
}

GridPlan GridAStar(const OccupancyGrid& grid, GridCell start, GridCell goal,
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
  const size_t n = size_t(w) * grid.height();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<uint32_t> parent(n, UINT32_MAX);
  std::vector<char> closed(n, 0);
  std::priority_queue<Open> open;
  const uint32_t s = static_cast<uint32_t>(grid.Index(start.x, start.y));
  const uint32_t t = static_cast<uint32_t>(grid.Index(goal.x, goal.y));
  g[s] = 0;
  open.push({Octile(start, goal), 0, s});
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.cell]) continue;
    closed[top.cell] = 1;
    if ((++plan.expanded & 4095) == 0 && deadline.Expired()) {
      plan.status = PlanStatus::kTimeout;
      return plan;
    }
    if (top.cell == t) break;
    const int x = static_cast<int>(top.cell % w), y = static_cast<int>(top.cell / w);
    for (int k = 0; k < 8; ++k) {
      if (!LegalMove(grid, x, y, k)) continue;
      const int nx = x + kMoveDx[k], ny = y + kMoveDy[k];
      const uint32_t c = static_cast<uint32_t>(grid.Index(nx, ny));
      const double ng = top.g + (k >= 4 ? kSqrt2 : 1.0);
      if (closed[c] || ng >= g[c]) continue;
      g[c] = ng;
      parent[c] = top.cell;
      open.push({ng + Octile({nx, ny}, goal), ng, c});
    }
  }
  if (!closed[t]) {
    plan.status = PlanStatus::kNoPath;
    return plan;
  }
  plan.status = PlanStatus::kFound;
  plan.length = g[t];
  for (uint32_t c = t; c != UINT32_MAX; c = parent[c]) {
    plan.path.push_back({static_cast<int>(c % w), static_cast<int>(c / w)});
  }
  std::reverse(plan.path.begin(), plan.path.end());
  return plan;
}

ScenarioParse ParseScenarios(std::string_view text) {
  ScenarioParse out;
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
      out.error = {number,
                   "expected \"bucket map width height start_x start_y goal_x goal_y optimal\""};
      out.scenarios.clear();
      return out;
    }
    out.scenarios.push_back(std::move(s));
  }
  return out;
}

}  // namespace cspace::planner
