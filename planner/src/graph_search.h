#pragma once
// Internal: the two searches every planner here runs, over any graph of
// nodes 0..n-1 given by callbacks, so grid, polygon and voxel planners share
// one A* and one Lazy Theta* (their graphs differ, the algorithms do not).

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/plan.h"

namespace cspace::planner::detail {

struct SearchOutcome {
  PlanStatus status = PlanStatus::kNoPath;  // kFound, kNoPath or kTimeout
  std::vector<std::uint32_t> path;          // nodes from start to goal
  double length = 0.0;                      // of the path, in the search's own costs
  std::size_t expanded = 0;
};

// A search's per-node state without a pass over every node: `state` is
// zeroed (one byte a node: 0 unseen, 1 reached, 2 closed), and g and parent
// are left unwritten until a node is reached, so a search that touches few
// of a large graph's nodes (an SE(2) graph has cells x headings) costs few
// pages rather than a fill of 13 bytes a node.
struct NodeStates {
  explicit NodeStates(std::size_t n)
      : state(n, 0),
        g(std::make_unique_for_overwrite<double[]>(n)),
        parent(std::make_unique_for_overwrite<std::uint32_t[]>(n)) {}
  bool Reached(std::uint32_t c) const { return state[c] != 0; }
  bool Closed(std::uint32_t c) const { return state[c] == 2; }
  // g of a node, infinity until reached.
  double G(std::uint32_t c) const {
    return state[c] != 0 ? g[c] : std::numeric_limits<double>::infinity();
  }
  void Reach(std::uint32_t c, double cost, std::uint32_t from) {
    if (state[c] == 0) state[c] = 1;
    g[c] = cost;
    parent[c] = from;
  }
  void Close(std::uint32_t c) { state[c] = 2; }

  std::vector<std::uint8_t> state;
  std::unique_ptr<double[]> g;
  std::unique_ptr<std::uint32_t[]> parent;
};

// Follows parents from the goal t back to the start s.
template <class Parents>
std::vector<std::uint32_t> TracePath(const Parents& parent, std::uint32_t s, std::uint32_t t) {
  std::vector<std::uint32_t> path;
  for (std::uint32_t c = t;; c = parent[c]) {
    path.push_back(c);
    if (c == s) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// A*. neighbors(c, visit) calls visit(nb, cost) for every move from c;
// heuristic(c) is a consistent lower bound of the cost from c to t. Ties on f
// go to the larger g. The deadline is checked every (check_mask + 1)
// expansions. O(n log n).
template <class Neighbors, class Heuristic>
SearchOutcome AStar(std::size_t n, std::uint32_t s, std::uint32_t t, Neighbors&& neighbors,
                    Heuristic&& heuristic, const geometry::Deadline& deadline,
                    std::size_t check_mask = 4095) {
  struct Open {
    double f, g;
    std::uint32_t node;
    bool operator<(const Open& o) const { return f > o.f || (f == o.f && g < o.g); }
  };
  SearchOutcome out;
  NodeStates nodes(n);
  std::priority_queue<Open> open;
  nodes.Reach(s, 0, UINT32_MAX);
  open.push({heuristic(s), 0, s});
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (nodes.Closed(top.node)) continue;
    nodes.Close(top.node);
    if ((++out.expanded & check_mask) == 0 && deadline.Expired()) {
      out.status = PlanStatus::kTimeout;
      return out;
    }
    if (top.node == t) break;
    neighbors(top.node, [&](std::uint32_t c, double cost) {
      const double ng = top.g + cost;
      if (nodes.Closed(c) || ng >= nodes.G(c)) return;
      nodes.Reach(c, ng, top.node);
      open.push({ng + heuristic(c), ng, c});
    });
  }
  if (!nodes.Closed(t)) return out;
  out.status = PlanStatus::kFound;
  out.length = nodes.g[t];
  out.path = TracePath(nodes.parent, s, t);
  return out;
}

// Lazy Theta* (Nash, Koenig & Tovey, AAAI 2010) on the graph of neighbors
// (their costs are ignored: links cost dist(a, b)). A node's parent link is
// assumed visible when it is set and checked with visible(parent, node) when
// the node is expanded; a failed link falls back to the best closed
// neighbour. The heuristic is dist(node, t).
template <class Neighbors, class Distance, class Visible>
SearchOutcome LazyThetaStar(std::size_t n, std::uint32_t s, std::uint32_t t, Neighbors&& neighbors,
                            Distance&& dist, Visible&& visible, const geometry::Deadline& deadline,
                            std::size_t check_mask = 4095) {
  SearchOutcome out;
  NodeStates nodes(n);
  double* gc = nodes.g.get();
  std::uint32_t* parent = nodes.parent.get();
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  nodes.Reach(s, 0, s);
  open.push({dist(s, t), s});
  while (!open.empty()) {
    const std::uint32_t c = open.top().second;
    open.pop();
    if (nodes.Closed(c)) continue;
    // Every node on the open list was reached, so its gc and parent are set.
    if (parent[c] != c && !visible(parent[c], c)) {
      gc[c] = std::numeric_limits<double>::infinity();
      neighbors(c, [&](std::uint32_t nb, double) {
        if (!nodes.Closed(nb)) return;
        const double cand = gc[nb] + dist(nb, c);
        if (cand < gc[c]) {
          gc[c] = cand;
          parent[c] = nb;
        }
      });
    }
    nodes.Close(c);
    if ((++out.expanded & check_mask) == 0 && deadline.Expired()) {
      out.status = PlanStatus::kTimeout;
      return out;
    }
    if (c == t) break;
    neighbors(c, [&](std::uint32_t nb, double) {
      if (nodes.Closed(nb)) return;
      const std::uint32_t p = parent[c];
      const double cand = gc[p] + dist(p, nb);
      if (cand < nodes.G(nb)) {
        nodes.Reach(nb, cand, p);
        open.push({cand + dist(nb, t), nb});
      }
    });
  }
  if (!nodes.Closed(t)) return out;
  out.status = PlanStatus::kFound;
  out.length = gc[t];
  out.path = TracePath(parent, s, t);
  return out;
}

// The search a query picked, over one graph: A* with `heuristic`, or Lazy
// Theta* with `dist` and `visible` (its deadline checked every
// any_angle_check_mask + 1 expansions: line of sight may be costly).
template <class Neighbors, class Heuristic, class Distance, class Visible>
SearchOutcome RunSearch(Search search, std::size_t n, std::uint32_t s, std::uint32_t t,
                        Neighbors&& neighbors, Heuristic&& heuristic, Distance&& dist,
                        Visible&& visible, const geometry::Deadline& deadline,
                        std::size_t any_angle_check_mask = 4095) {
  if (search == Search::kAStar) return AStar(n, s, t, neighbors, heuristic, deadline);
  return LazyThetaStar(n, s, t, neighbors, dist, visible, deadline, any_angle_check_mask);
}

// RunSearch over a graph object of nodes 0..n-1 with members
// Neighbors(c, visit), Heuristic(c), Cost(a, b) (the any-angle distance) and
// Visible(a, b).
template <class Graph>
SearchOutcome SearchGraph(Search search, Graph& graph, std::size_t n, std::uint32_t s,
                          std::uint32_t t, const geometry::Deadline& deadline) {
  return RunSearch(
      search, n, s, t, [&](std::uint32_t c, auto&& visit) { graph.Neighbors(c, visit); },
      [&](std::uint32_t c) { return graph.Heuristic(c); },
      [&](std::uint32_t a, std::uint32_t b) { return graph.Cost(a, b); },
      [&](std::uint32_t a, std::uint32_t b) { return graph.Visible(a, b); }, deadline);
}

// A search over an occupancy grid's cells as a GridPlan.
inline GridPlan ToGridPlan(const OccupancyGrid& grid, const SearchOutcome& search) {
  GridPlan plan;
  plan.cells = std::size_t(grid.width()) * grid.height();
  plan.status = search.status;
  plan.expanded = search.expanded;
  plan.length = search.length;
  for (std::uint32_t c : search.path) plan.path.push_back(CellAt(grid, c));
  return plan;
}

}  // namespace cspace::planner::detail
