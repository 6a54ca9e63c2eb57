#include "cspace/planner/plan_se2.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <utility>

#include "cspace/geometry/cspace_se2.h"
#include "graph_search.h"
#include "grid_join.h"
#include "parallel_ranges.h"
#include "se2_turns.h"

namespace cspace::planner {

using geometry::Point2;

LayeredGrid2::LayeredGrid2(std::vector<geometry::PolygonSet> layers, const GridFrame& frame,
                           int threads)
    : frame_(frame), grids_(layers.size()) {
  detail::ParallelRanges(layers.size(), threads, 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) grids_[i] = RasterizeConservative(layers[i], frame_);
  });
  blocked_everywhere_ = OccupancyGrid(frame_.width, frame_.height);
  for (int y = 0; y < frame_.height; ++y) {
    for (int x = 0; x < frame_.width; ++x) {
      bool blocked = true;
      for (std::size_t i = 0; blocked && i < grids_.size(); ++i) blocked = grids_[i].Blocked(x, y);
      blocked_everywhere_.SetBlocked(x, y, blocked);
    }
  }
  spaces_.reserve(layers.size());
  for (geometry::PolygonSet& set : layers) spaces_.emplace_back(std::move(set));
}

namespace {

using detail::Wrap;

double Distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Checks every motion of out.path exactly and measures it; a failed check
// (a bug, never expected) drops the plan.
void Finish(const LayeredGrid2& space, const FreeSpace2d& start_space,
            const FreeSpace2d& goal_space, const Se2Query& q, Se2Plan& out) {
  out.path.erase(std::unique(out.path.begin(), out.path.end()), out.path.end());
  out.length = out.turning = 0;
  bool ok = true;
  for (std::size_t k = 1; ok && k < out.path.size(); ++k) {
    const Pose2& a = out.path[k - 1];
    const Pose2& b = out.path[k];
    if (a.p == b.p) {
      ok = detail::TurnFree(space.headings(), a.theta, b.theta,
                            [&](std::size_t layer) { return space.space(layer).Free(a.p); });
      out.turning += std::fabs(Wrap(b.theta - a.theta));
    } else if (a.theta == b.theta) {
      const std::size_t layer = geometry::LayerOf(a.theta, space.headings());
      // The endpoints' exact C-obstacles see only the first and the last
      // translation, within EndpointRadius (EndpointObstacles may hold no
      // more than that neighbourhood needs).
      const double near = EndpointRadius(space.frame());
      ok = space.space(layer).FreeMotion(a.p, b.p) ||
           (k == 1 && a == q.start && Distance(a.p, b.p) <= near &&
            start_space.FreeMotion(a.p, b.p)) ||
           (k + 1 == out.path.size() && b == q.goal && Distance(a.p, b.p) <= near &&
            goal_space.FreeMotion(a.p, b.p));
      out.length += Distance(a.p, b.p);
    } else {
      ok = false;
    }
  }
  if (!ok) {
    out.status = PlanStatus::kNoPath;
    out.path.clear();
    out.length = out.turning = 0;
  }
  out.cost = out.length + q.turn_cost * out.turning;
}

// The search's graph: node layer * cells + cell for the grid nodes, and the
// start and goal as nodes of their own, joined to free cells of their
// layers.
class Se2Graph {
 public:
  Se2Graph(const LayeredGrid2& space, const FreeSpace2d& start_space, const FreeSpace2d& goal_space,
           const Se2Query& q)
      : space_(space),
        f_(space.frame()),
        q_(q),
        k_(space.headings()),
        cells_(static_cast<std::uint32_t>(std::size_t(f_.width) * f_.height)),
        start_layer_(geometry::LayerOf(q.start.theta, k_)),
        goal_layer_(geometry::LayerOf(q.goal.theta, k_)),
        start_space_(start_space),
        goal_space_(goal_space),
        sight_(k_),
        turns_(detail::MakeTurnCosts(k_, goal_layer_, q.turn_cost / f_.resolution)) {
    entry_ = JoinEndpoint(q.start.p, start_layer_, /*start=*/true);
    exit_ = JoinEndpoint(q.goal.p, goal_layer_, /*start=*/false);
    if (q.search == Search::kAStar) DistanceToExits();
  }

  std::size_t nodes() const { return std::size_t(cells_) * k_ + 2; }
  std::uint32_t start() const { return static_cast<std::uint32_t>(cells_ * k_); }
  std::uint32_t goal() const { return start() + 1; }
  bool joined() const { return !entry_.cells.empty() && !exit_.cells.empty(); }

  std::size_t Layer(std::uint32_t n) const { return n / cells_; }
  GridCell Cell(std::uint32_t n) const { return CellAt(space_.grid(0), n % cells_); }
  Pose2 At(std::uint32_t n) const {
    if (n == start()) return q_.start;
    if (n == goal()) return q_.goal;
    const GridCell c = Cell(n);
    return {f_.Center(c.x, c.y), geometry::LayerHeading(Layer(n), k_)};
  }

  // Cost in cell units: the translation plus the turn the shorter way.
  double Cost(std::uint32_t a, std::uint32_t b) const {
    const Pose2 pa = At(a), pb = At(b);
    return (Distance(pa.p, pb.p) + q_.turn_cost * std::fabs(Wrap(pb.theta - pa.theta))) /
           f_.resolution;
  }

  template <class Visit>
  void Neighbors(std::uint32_t n, Visit&& visit) const {
    if (n >= start()) {
      const bool from_start = n == start();
      const std::size_t layer = from_start ? start_layer_ : goal_layer_;
      for (std::uint32_t c : from_start ? entry_.cells : exit_.cells) {
        const auto node = static_cast<std::uint32_t>(layer * cells_ + c);
        visit(node, Cost(n, node));
      }
      return;
    }
    const std::size_t layer = Layer(n);
    const std::uint32_t cell = n % cells_;
    const auto base = static_cast<std::uint32_t>(layer * cells_);
    ForEachGridMove(space_.grid(layer), Cell(n),
                    [&](std::uint32_t c, double cost) { visit(base + c, cost); });
    for (const std::size_t to : {(layer + 1) % k_, (layer + k_ - 1) % k_}) {
      if (space_.grid(to).Blocked(int(cell % f_.width), int(cell / f_.width))) continue;
      visit(static_cast<std::uint32_t>(to * cells_ + cell), turns_.step);
    }
    if (layer == start_layer_ && Joined(entry_, cell)) visit(start(), Cost(n, start()));
    if (layer == goal_layer_ && Joined(exit_, cell)) visit(goal(), Cost(n, goal()));
  }

  // The grid distance from the node's cell to the nearest exit over the
  // cells free in some layer (DistanceToExits), plus the turn to the goal's
  // layer: each term bounds the moves of its kind from below and neither
  // changes under the other's moves, so the sum is consistent.
  double Heuristic(std::uint32_t n) const {
    if (n >= start()) return 0.0;
    return to_exit_[n % cells_] + turns_.to_goal[Layer(n)];
  }

  // Dijkstra over the cells free in at least one layer from the exit cells,
  // with the grid's 8 moves (a diagonal needs both side cells free in some
  // layer): every path of the graph to the goal projects onto such a path to
  // an exit, so this lower-bounds its translations. Cells that reach no exit
  // get infinity, which prunes them. O(cells log cells).
  void DistanceToExits() {
    const OccupancyGrid& blocked_everywhere = space_.blocked_everywhere();
    to_exit_.assign(cells_, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (std::uint32_t c : exit_.cells) {
      to_exit_[c] = 0;
      open.push({0.0, c});
    }
    while (!open.empty()) {
      // Not a structured binding: clang 15 (the fuzz build) cannot capture one.
      const double d = open.top().first;
      const std::uint32_t c = open.top().second;
      open.pop();
      if (d > to_exit_[c]) continue;
      ForEachGridMove(blocked_everywhere, CellAt(blocked_everywhere, c),
                      [&](std::uint32_t nb, double cost) {
                        if (d + cost < to_exit_[nb]) {
                          to_exit_[nb] = d + cost;
                          open.push({d + cost, nb});
                        }
                      });
    }
  }

  // For Lazy Theta*: whether the straight motion between two nodes is free:
  // inside one layer seen against its edges, a turn between neighbouring
  // layers at a free cell, or an endpoint's link to its joined cells.
  bool Visible(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    if (b == goal() && a == start()) return false;
    const Pose2 pa = At(a), pb = At(b);
    if (b >= start()) {
      const bool to_start = b == start();
      if (Layer(a) != (to_start ? start_layer_ : goal_layer_)) return false;
      // Beyond EndpointRadius, the layer (which holds the endpoint's heading).
      if (Distance(pa.p, pb.p) > EndpointRadius(f_))
        return SightOf(Layer(a)).Clear(pb.p, pa.p, &seen_);
      return EndpointEdges(to_start).Clear(pb.p, pa.p, &seen_);
    }
    if (Layer(a) == Layer(b)) return SightOf(Layer(a)).Clear(pa.p, pb.p, &seen_);
    if (pa.p != pb.p) return false;
    const std::size_t d = (Layer(b) + k_ - Layer(a)) % k_;
    return d == 1 || d == k_ - 1;  // both nodes are free cells
  }

 private:
  static bool Joined(const detail::Join& join, std::uint32_t cell) {
    return std::binary_search(join.cells.begin(), join.cells.end(), cell);
  }

  // The endpoint's own cell when its layer's grid leaves it free (the motion
  // to its centre stays in the cell), else the free cells it sees at its
  // own heading (exact edges).
  detail::Join JoinEndpoint(const Point2& p, std::size_t layer, bool start) {
    const OccupancyGrid& grid = space_.grid(layer);
    const GridCell at = detail::CellOf(f_, p);
    if (!grid.Blocked(at.x, at.y))
      return detail::Join{{static_cast<std::uint32_t>(grid.Index(at.x, at.y))}, 0};
    const EdgeIndex2d& edges = EndpointEdges(start);
    return detail::JoinCells(grid, f_, at,
                             [&](const Point2& centre) { return edges.Clear(p, centre, &seen_); });
  }

  // The edges of the C-obstacles at the start's (goal's) own heading, built
  // when a join or a line of sight first needs them.
  const EdgeIndex2d& EndpointEdges(bool start) {
    std::optional<EdgeIndex2d>& edges = start ? start_edges_ : goal_edges_;
    if (!edges) edges = FrameEdgeIndex((start ? start_space_ : goal_space_).c_obstacles(), f_);
    return *edges;
  }

  const EdgeIndex2d& SightOf(std::size_t layer) {
    if (!sight_[layer]) sight_[layer] = FrameEdgeIndex(space_.space(layer).c_obstacles(), f_);
    return *sight_[layer];
  }

  const LayeredGrid2& space_;
  const GridFrame& f_;
  const Se2Query& q_;
  std::size_t k_;
  std::uint32_t cells_;
  std::size_t start_layer_, goal_layer_;
  const FreeSpace2d &start_space_, &goal_space_;
  std::optional<EdgeIndex2d> start_edges_, goal_edges_;
  std::vector<std::optional<EdgeIndex2d>> sight_;
  EdgeIndex2d::Seen seen_;
  detail::Join entry_, exit_;
  std::vector<double> to_exit_;  // A*'s translation bound, per cell
  detail::TurnCosts turns_;      // in cell units
};

// The poses of a node path: the start, its translation to the first cell at
// its own heading and the turn to the layer's, the layers' moves and turns,
// and the turn to the goal's heading and its translation at the last cell.
std::vector<Pose2> Poses(const Se2Graph& graph, const std::vector<std::uint32_t>& nodes) {
  std::vector<Pose2> path;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Pose2 here = graph.At(nodes[k]);
    if (k > 0 && nodes[k - 1] == graph.start()) path.push_back({here.p, path.back().theta});
    if (nodes[k] == graph.goal()) path.push_back({path.back().p, here.theta});
    path.push_back(here);
  }
  return path;
}

}  // namespace

double EndpointRadius(const GridFrame& frame) {
  return 17 * std::sqrt(2.0) * frame.resolution * (1 + 1e-12);
}

std::vector<std::size_t> EndpointObstacles(const std::vector<geometry::RoundedShape2>& obstacles,
                                           const geometry::RoundedShape2& robot,
                                           geometry::Point2 reference, double tolerance,
                                           geometry::Point2 p, const GridFrame& frame) {
  // Twice the tolerance and a relative margin for the rounding of the boxes
  // and of the distance: a generous reach only keeps an obstacle more.
  const double reach = (geometry::CoreReach(robot, reference) + robot.radius + 2 * tolerance +
                        EndpointRadius(frame)) *
                       (1 + 1e-9);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const geometry::Box2 b = geometry::ShapeBox(obstacles[i]);
    const double dx = std::max({b.x0 - p.x, 0.0, p.x - b.x1});
    const double dy = std::max({b.y0 - p.y, 0.0, p.y - b.y1});
    if (std::hypot(dx, dy) <= reach) out.push_back(i);
  }
  return out;
}

Se2Plan PlanSe2(const LayeredGrid2& space, const FreeSpace2d& start_space,
                const FreeSpace2d& goal_space, const Se2Query& q) {
  Se2Plan out;
  const GridFrame& f = space.frame();
  out.cells = std::size_t(f.width) * f.height * space.headings();
  if (!detail::InFrame(f, detail::CellOf(f, q.start.p)) ||
      !detail::InFrame(f, detail::CellOf(f, q.goal.p))) {
    out.status = PlanStatus::kOutOfBounds;
    return out;
  }
  if (out.cells + 2 > UINT32_MAX) {  // node ids are 32-bit
    out.status = PlanStatus::kLimitExceeded;
    return out;
  }
  if (!start_space.Free(q.start.p)) {
    out.status = PlanStatus::kStartInCollision;
    return out;
  }
  if (!goal_space.Free(q.goal.p)) {
    out.status = PlanStatus::kGoalInCollision;
    return out;
  }
  Se2Graph graph(space, start_space, goal_space, q);
  if (!graph.joined()) return out;  // an endpoint reaches no free cell of its layer
  const detail::SearchOutcome search =
      detail::SearchGraph(q.search, graph, graph.nodes(), graph.start(), graph.goal(), q.deadline);
  out.status = search.status;
  out.expanded = search.expanded;
  if (search.status != PlanStatus::kFound) return out;
  out.path = Poses(graph, search.path);
  Finish(space, start_space, goal_space, q, out);
  return out;
}

}  // namespace cspace::planner
