// Plan on an occupancy grid through the polygons of its blocked cells: the
// exact shortest path, tightened grid paths and proofs of no_path.
#include <cmath>

#include "cspace/planner/grid_astar.h"
#include "cspace/planner/plan.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

Point2 Centre(GridCell c) { return {c.x + 0.5, c.y + 0.5}; }

double Length(const std::vector<Point2>& path) {
  double sum = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    sum += std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
  }
  return sum;
}

// The polygon plan (exact search, or only its proof) between the centres.
PathPlan PlanExact(const GridPolygons2& space, const PlanQuery<GridCell>& q) {
  const OccupancyGrid none;  // the exact search needs no grid
  const GridFrame frame{{0.0, 0.0}, 1.0, space.grid.width(), space.grid.height()};
  const PolygonGrid2 polygons{space.paths.free_space().c_obstacles(), none, frame, &space.paths};
  PlanQuery<Point2> query{Centre(q.start), Centre(q.goal), Search::kExact, q.deadline};
  return Plan(polygons, query);
}

// Plan's answer, its cell count aside.
PathPlan PlanCells(const GridPolygons2& space, const PlanQuery<GridCell>& q) {
  const OccupancyGrid& grid = space.grid;
  PathPlan out;
  out.answered_by = q.search;
  if (auto status = CheckEndpoints(grid, q.start, q.goal)) {
    out.status = *status;
    return out;
  }
  if (q.search == Search::kExact) return PlanExact(space, q);
  const GridPlan plan = Plan(grid, q);
  out.status = plan.status;
  out.expanded = plan.expanded;
  if (plan.status == PlanStatus::kNoPath && q.refine) {
    // The hole that walls the endpoints apart, found before any search.
    PathPlan proven = PlanExact(space, q);
    proven.expanded += out.expanded;
    return proven;
  }
  if (plan.status != PlanStatus::kFound) return out;
  for (const GridCell& c : plan.path) out.path.push_back(Centre(c));
  // Every segment between centres touches no blocked cell (A* cuts no
  // corner, any-angle sight is the closed supercover), as Tighten needs.
  if (q.refine) out.path = space.paths.Tighten(std::move(out.path), q.deadline);
  out.length = Length(out.path);
  return out;
}

}  // namespace

PathPlan Plan(const GridPolygons2& space, const PlanQuery<GridCell>& q) {
  PathPlan out = PlanCells(space, q);
  out.cells = std::size_t(space.grid.width()) * space.grid.height();
  return out;
}

}  // namespace cspace::planner
