// The occupancy-grid form of the SE(2) planner (plan_se2.h): a footprint's
// orientation layers by dilation, and the search over (cell, layer).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <optional>

#include "cspace/geometry/cspace_se2.h"
#include "cspace/geometry/index_math.h"
#include "cspace/planner/grid_theta_star.h"
#include "cspace/planner/plan_se2.h"
#include "graph_search.h"
#include "parallel_ranges.h"
#include "se2_turns.h"

namespace cspace::planner {
namespace {

using detail::Wrap;
using geometry::Result;

// sqrt(2) / 2, rounded up.
constexpr double kHalfDiagonal = 0.70710678118654758;

// The cells of the footprint turned to theta, grown by `grow` and moved by
// `offset` from its cell's centre, as offsets from the robot's cell.
Result<std::vector<std::pair<int, int>>> TurnedOffsets(const OccupancyGrid& map,
                                                       const geometry::RoundedShape2& footprint,
                                                       double theta, double grow, double tolerance,
                                                       std::size_t max_cells,
                                                       geometry::Vector2 offset = {}) {
  const geometry::RoundedShape2 shape =
      geometry::Translated(geometry::TurnedAndGrown(footprint, {0, 0}, theta, grow), offset);
  auto polygon =
      geometry::ConservativePolygon(shape, tolerance, geometry::ShapeMagnitude(shape), {}, 0);
  if (!polygon.ok()) return polygon.error();
  auto offsets = FootprintOffsets(polygon.value().polygon, map.width(), map.height(), max_cells);
  if (!offsets) {
    return geometry::Error{
        geometry::Status::kLimitExceeded,
        "the footprint's window of cells exceeds the limit of " + std::to_string(max_cells),
        {},
        geometry::Limit::kGridCells};
  }
  return std::move(offsets).value();
}

// Whether the footprint with these offsets, at `cell`, meets a blocked cell
// or leaves the map.
bool OffsetsHit(const OccupancyGrid& map, const std::vector<std::pair<int, int>>& offsets,
                GridCell cell) {
  return std::any_of(offsets.begin(), offsets.end(), [&](const std::pair<int, int>& o) {
    const int x = cell.x + o.first, y = cell.y + o.second;
    return !map.Inside(x, y) || map.Blocked(x, y);
  });
}

}  // namespace

Result<FootprintLayers> BuildFootprintLayers(const OccupancyGrid& map,
                                             const geometry::RoundedShape2& footprint,
                                             std::size_t headings, double tolerance,
                                             std::size_t max_cells, int threads, double margin) {
  FootprintLayers out;
  out.reach = geometry::CoreReach(footprint, {0, 0});
  out.sweep_radius = geometry::SweepRadius(out.reach, headings);
  out.margin = margin;
  out.growth = out.sweep_radius + kHalfDiagonal + margin;
  out.grids.resize(headings);
  std::vector<std::optional<geometry::Error>> errors(headings);
  detail::ParallelRanges(headings, threads, 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      auto offsets = TurnedOffsets(map, footprint, geometry::LayerHeading(i, headings), out.growth,
                                   tolerance, max_cells);
      if (!offsets.ok()) {
        errors[i] = offsets.error();
        continue;
      }
      out.grids[i] = DilateByOffsets(map, offsets.value());
    }
  });
  for (const auto& error : errors) {
    if (error) return *error;
  }
  return out;
}

namespace {

// The search's graph: node layer * cells + cell.
class GridSe2Graph {
 public:
  GridSe2Graph(const FootprintLayers& layers, const GridSe2Query& q)
      : grids_(layers.grids),
        q_(q),
        k_(grids_.size()),
        width_(grids_[0].width()),
        cells_(static_cast<std::uint32_t>(std::size_t(width_) * grids_[0].height())),
        turns_(detail::MakeTurnCosts(k_, geometry::LayerOf(q.goal.theta, k_), q.turn_cost)) {}

  std::size_t nodes() const { return std::size_t(cells_) * k_; }
  std::uint32_t Node(std::size_t layer, GridCell c) const {
    return static_cast<std::uint32_t>(layer * cells_ + std::size_t(c.y) * width_ + c.x);
  }
  std::size_t Layer(std::uint32_t n) const { return n / cells_; }
  GridCell Cell(std::uint32_t n) const {
    const std::uint32_t c = n % cells_;
    return {static_cast<int>(c % width_), static_cast<int>(c / width_)};
  }

  template <class Visit>
  void Neighbors(std::uint32_t n, Visit&& visit) const {
    const std::size_t layer = Layer(n);
    const auto base = static_cast<std::uint32_t>(layer * cells_);
    const GridCell c = Cell(n);
    ForEachGridMove(grids_[layer], c, [&](std::uint32_t m, double cost) { visit(base + m, cost); });
    for (const std::size_t to : {(layer + 1) % k_, (layer + k_ - 1) % k_}) {
      if (!grids_[to].Blocked(c.x, c.y)) visit(Node(to, c), turns_.step);
    }
  }
  double Heuristic(std::uint32_t n) const {
    return Octile(Cell(n), q_.goal.cell) + turns_.to_goal[Layer(n)];
  }
  double Cost(std::uint32_t a, std::uint32_t b) const {
    const GridCell ca = Cell(a), cb = Cell(b);
    return std::hypot(ca.x - cb.x, ca.y - cb.y) +
           q_.turn_cost * std::fabs(Wrap(geometry::LayerHeading(Layer(b), k_) -
                                         geometry::LayerHeading(Layer(a), k_)));
  }
  // A line of sight inside a layer, or a turn to a neighbouring layer.
  bool Visible(std::uint32_t a, std::uint32_t b) const {
    if (Layer(a) == Layer(b)) return GridLineOfSight(grids_[Layer(a)], Cell(a), Cell(b));
    const std::size_t d = (Layer(b) + k_ - Layer(a)) % k_;
    return Cell(a) == Cell(b) && (d == 1 || d == k_ - 1);
  }

 private:
  const std::vector<OccupancyGrid>& grids_;
  const GridSe2Query& q_;
  std::size_t k_;
  int width_;
  std::uint32_t cells_;
  detail::TurnCosts turns_;
};

// Checks every move and turn of out.path against the layers and measures
// it; a failed check (a bug, never expected) drops the plan.
void Finish(const FootprintLayers& layers, const GridSe2Query& q, GridSe2Plan& out) {
  out.path.erase(std::unique(out.path.begin(), out.path.end()), out.path.end());
  const std::size_t k = layers.grids.size();
  out.length = out.turning = 0;
  bool ok = true;
  for (std::size_t m = 1; ok && m < out.path.size(); ++m) {
    const GridPose &a = out.path[m - 1], &b = out.path[m];
    if (a.cell == b.cell) {
      ok = detail::TurnFree(k, a.theta, b.theta, [&](std::size_t layer) {
        return !layers.grids[layer].Blocked(a.cell.x, a.cell.y);
      });
      out.turning += std::fabs(Wrap(b.theta - a.theta));
    } else {
      const OccupancyGrid& grid = layers.grids[geometry::LayerOf(a.theta, k)];
      ok = a.theta == b.theta && GridLineOfSight(grid, a.cell, b.cell);
      out.length += std::hypot(a.cell.x - b.cell.x, a.cell.y - b.cell.y);
    }
  }
  if (!ok) {
    out.status = PlanStatus::kNoPath;
    out.path.clear();
    out.length = out.turning = 0;
  }
  out.cost = out.length + q.turn_cost * out.turning;
}

}  // namespace

Result<GridSe2Plan> PlanSe2(const OccupancyGrid& map, const geometry::RoundedShape2& footprint,
                            const FootprintLayers& layers, double tolerance,
                            const GridSe2Query& q) {
  GridSe2Plan out;
  const std::size_t k = layers.grids.size();
  out.cells = std::size_t(map.width()) * map.height() * k;
  if (!map.Inside(q.start.cell.x, q.start.cell.y) || !map.Inside(q.goal.cell.x, q.goal.cell.y)) {
    out.status = PlanStatus::kOutOfBounds;
    return out;
  }
  if (out.cells > UINT32_MAX) {
    out.status = PlanStatus::kLimitExceeded;
    return out;
  }
  for (const GridPose* end : {&q.start, &q.goal}) {
    // Inside the layers' grown footprints, whose windows were allowed.
    auto offsets = TurnedOffsets(map, footprint, end->theta, layers.margin, tolerance, SIZE_MAX,
                                 end == &q.start ? q.start_offset : q.goal_offset);
    if (!offsets.ok()) return offsets.error();
    if (OffsetsHit(map, offsets.value(), end->cell)) {
      out.status = end == &q.start ? PlanStatus::kStartInCollision : PlanStatus::kGoalInCollision;
      return out;
    }
  }
  const std::size_t ls = geometry::LayerOf(q.start.theta, k),
                    lg = geometry::LayerOf(q.goal.theta, k);
  // Free at its own heading, an endpoint may still not turn to its layer's.
  if (layers.grids[ls].Blocked(q.start.cell.x, q.start.cell.y) ||
      layers.grids[lg].Blocked(q.goal.cell.x, q.goal.cell.y)) {
    return out;
  }
  const GridSe2Graph graph(layers, q);
  const detail::SearchOutcome search =
      detail::SearchGraph(q.search, graph, graph.nodes(), graph.Node(ls, q.start.cell),
                          graph.Node(lg, q.goal.cell), q.deadline);
  out.status = search.status;
  out.expanded = search.expanded;
  if (search.status != PlanStatus::kFound) return out;
  out.path.push_back(q.start);
  for (const std::uint32_t n : search.path)
    out.path.push_back({graph.Cell(n), geometry::LayerHeading(graph.Layer(n), k)});
  out.path.push_back(q.goal);
  Finish(layers, q, out);
  return out;
}

MapFootprint FootprintInCells(const geometry::RoundedShape2& world, const MapFrame& frame,
                              const OccupancyGrid& map) {
  const double k = 1.0 / frame.resolution;
  geometry::RoundedShape2 shape = world;
  auto scale = [k](geometry::Point2 p) { return geometry::Point2{p.x * k, p.y * k}; };
  for (geometry::Point2& p : shape.polygon.outer) p = scale(p);
  for (auto& hole : shape.polygon.holes) {
    for (geometry::Point2& p : hole) p = scale(p);
  }
  shape.a = scale(world.a);
  shape.b = scale(world.b);
  shape.radius = world.radius * k;
  // Each scaled coordinate is off by half an ulp, and the frame's transforms
  // by a few ulps of the map's extent and of the origin in cells; 2^-44 of
  // their sum bounds both with room.
  const double origin = std::max(std::fabs(frame.origin.x), std::fabs(frame.origin.y)) * k;
  const double extent = double(map.width()) + double(map.height());
  return {shape, 0x1p-44 * (geometry::ShapeMagnitude(shape) + shape.radius + origin + extent)};
}

Result<Se2Plan> PlanSe2OnMap(const OccupancyGrid& map, const MapFrame& frame,
                             const geometry::RoundedShape2& footprint,
                             const FootprintLayers& layers, double tolerance,
                             const MapSe2Query& q) {
  Se2Plan out;
  GridSe2Query grid_query;
  grid_query.search = q.search;
  grid_query.turn_cost = q.turn_cost / frame.resolution;
  grid_query.deadline = q.deadline;
  bool inside = true;
  auto place = [&](const Pose2& pose, GridPose* cell, geometry::Vector2* offset) {
    const geometry::Point2 c = frame.ToCells(pose.p);
    // Clamped, so a point far off the map cannot overflow.
    cell->cell = {geometry::FloorIndex(c.x, -1, map.width()),
                  geometry::FloorIndex(c.y, -1, map.height())};
    cell->theta = pose.theta - frame.yaw;
    inside = inside && map.Inside(cell->cell.x, cell->cell.y);
    *offset = {c.x - (cell->cell.x + 0.5), c.y - (cell->cell.y + 0.5)};
  };
  place(q.start, &grid_query.start, &grid_query.start_offset);
  place(q.goal, &grid_query.goal, &grid_query.goal_offset);
  out.cells = std::size_t(map.width()) * map.height() * layers.grids.size();
  if (!inside) {
    out.status = PlanStatus::kOutOfBounds;
    return out;
  }
  auto plan = PlanSe2(map, footprint, layers, tolerance, grid_query);
  if (!plan.ok()) return plan.error();
  const GridSe2Plan& g = plan.value();
  out.status = g.status;
  out.expanded = g.expanded;
  out.cells = g.cells;
  if (g.status != PlanStatus::kFound) return out;
  // The joins between the endpoints and their cells' centres, unless an
  // endpoint is at its centre (within rounding), then the grid path's poses
  // through the frame: its first and last keep the endpoints' headings.
  const bool start_join = std::hypot(grid_query.start_offset.x, grid_query.start_offset.y) > 1e-9;
  const bool goal_join = std::hypot(grid_query.goal_offset.x, grid_query.goal_offset.y) > 1e-9;
  const std::size_t last = g.path.size() - 1;
  out.path.push_back(q.start);
  for (std::size_t i = 0; i <= last; ++i) {
    if ((i == 0 && !start_join) || (i == last && !goal_join)) continue;
    double theta = i == 0      ? q.start.theta
                   : i == last ? q.goal.theta
                               : Wrap(g.path[i].theta + frame.yaw);
    if (i != 0 && i != last && theta < 0) theta += 2 * std::numbers::pi;
    const GridCell c = g.path[i].cell;
    out.path.push_back({frame.ToWorld({c.x + 0.5, c.y + 0.5}), theta});
  }
  out.path.push_back(q.goal);
  // The joins are straight: the first and last motions when there are joins.
  out.length = g.length * frame.resolution;
  auto distance = [](const Pose2& a, const Pose2& b) {
    return std::hypot(a.p.x - b.p.x, a.p.y - b.p.y);
  };
  if (start_join) out.length += distance(out.path[0], out.path[1]);
  if (goal_join) out.length += distance(out.path[out.path.size() - 2], out.path.back());
  out.turning = g.turning;
  out.cost = out.length + q.turn_cost * out.turning;
  return out;
}

}  // namespace cspace::planner
