#include "cspace/planner/shortest_path_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <type_traits>
#include <utility>

#include "cspace/geometry/index_math.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "mutual_tangents_2d.h"

namespace cspace::planner {
namespace {

using geometry::Orientation;
using geometry::Point2;

constexpr std::size_t kMaxOpen = std::size_t(1) << 22;  // 64 MB of 16-byte entries
constexpr int kMaxPasses = 64;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// sqrt(dx^2 + dy^2), a few times faster than std::hypot (which the search
// calls for every corner it expands past); hypot only where the squares
// overflow.
double Dist(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, d2 = dx * dx + dy * dy;
  return d2 <= std::numeric_limits<double>::max() ? std::sqrt(d2) : std::hypot(dx, dy);
}

double Length(const std::vector<Point2>& path) {
  double sum = 0;
  for (std::size_t k = 1; k < path.size(); ++k) sum += Dist(path[k - 1], path[k]);
  return sum;
}

geometry::Vector2 Unit(geometry::Vector2 v) {
  const double n = std::hypot(v.x, v.y);
  return {v.x / n, v.y / n};
}

// The box of every vertex of the set and the vertex count ({0, 0, 0, 0}
// and 0 when there are none).
std::pair<geometry::Box2, std::size_t> Extent(const geometry::PolygonSet& set) {
  geometry::Box2 box;
  std::size_t count = 0;
  auto grow = [&](const geometry::Ring& ring) {
    if (ring.empty()) return;
    box = count == 0 ? geometry::BoundingBox(ring)
                     : geometry::Union(box, geometry::BoundingBox(ring));
    count += ring.size();
  };
  for (const auto& polygon : set) {
    grow(polygon.outer);
    for (const auto& hole : polygon.holes) grow(hole);
  }
  return {box, count};
}

double Magnitude(const geometry::Box2& box) {
  return std::max({std::fabs(box.x0), std::fabs(box.y0), std::fabs(box.x1), std::fabs(box.y1)});
}

// The convex hull of points (exact orientations, collinear points dropped),
// counter-clockwise, as indices into points (Andrew's monotone chain).
std::vector<std::uint32_t> Hull(const std::vector<Point2>& points) {
  std::vector<std::uint32_t> order(points.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return geometry::LexLess(points[a], points[b]);
  });
  order.erase(std::unique(order.begin(), order.end(),
                          [&](std::uint32_t a, std::uint32_t b) { return points[a] == points[b]; }),
              order.end());
  if (order.size() < 3) return order;
  std::vector<std::uint32_t> hull(2 * order.size());
  std::size_t k = 0;
  auto add = [&](std::uint32_t i, std::size_t floor) {
    while (k >= floor && Orientation(points[hull[k - 2]], points[hull[k - 1]], points[i]) <= 0) --k;
    hull[k++] = i;
  };
  for (std::uint32_t i : order) add(i, 2);
  const std::size_t lower = k + 1;
  for (std::size_t j = order.size() - 1; j-- > 0;) add(order[j], lower);
  hull.resize(k - 1);
  return hull;
}

}  // namespace

ShortestPaths2d::ShortestPaths2d(geometry::PolygonSet c_obstacles, std::size_t keep_corners,
                                 std::size_t ellipse_from)
    : free_(std::move(c_obstacles)), ellipse_from_(ellipse_from) {
  const geometry::PolygonSet& set = free_.c_obstacles();
  const auto [box, vertices] = Extent(set);
  eta_ = std::ldexp(vertices == 0 ? 1.0 : std::max(1.0, Magnitude(box)), -40);
  auto add_ring = [&](const geometry::Ring& ring, bool outer) {
    // The polygon lies left of a counter-clockwise outer ring and of a
    // clockwise hole; a corner is convex for it when the ring turns that way.
    const int left = (geometry::SignedArea(ring) > 0) == outer ? 1 : -1;
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point2& prev = ring[(k + n - 1) % n];
      const Point2& at = ring[k];
      const Point2& next = ring[(k + 1) % n];
      if (Orientation(prev, at, next) != left) continue;
      // Off the corner along its outer bisector: d1 - d2 (the inward bisector
      // reversed) and the edges' outer normals both point that way, one
      // vanishing at a flat corner, the other at a spike; their sum never.
      const geometry::Vector2 d1 = Unit(at - prev), d2 = Unit(next - at);
      const geometry::Vector2 out =
          Unit({d1.x - d2.x + left * (d1.y + d2.y), d1.y - d2.y - left * (d1.x + d2.x)});
      const Point2 turn{at.x + eta_ * out.x, at.y + eta_ * out.y};
      corners_.push_back({at, prev, next, turn, free_.Free(turn)});
    }
  };
  for (const auto& polygon : set) {
    add_ring(polygon.outer, true);
    for (const auto& hole : polygon.holes) add_ring(hole, false);
  }
  if (keep_corners > 0) {
    // Only MutualScan reads them, and only when lists are kept.
    for (const Corner& c : corners_) {
      columns_.x.push_back(c.at.x);
      columns_.y.push_back(c.at.y);
      columns_.ux.push_back(c.prev.x - c.at.x);
      columns_.uy.push_back(c.prev.y - c.at.y);
      columns_.vx.push_back(c.next.x - c.at.x);
      columns_.vy.push_back(c.next.y - c.at.y);
      columns_.usable.push_back(c.usable ? 1 : 0);
    }
    mutual_once_ = std::make_unique<std::once_flag[]>(corners_.size());
    mutual_.resize(corners_.size());
    mutual_kept_.assign(corners_.size(), 0);
    mutual_budget_ = corners_.size() <= keep_corners ? std::numeric_limits<std::size_t>::max()
                                                     : keep_corners * keep_corners / 4;
  }
  if (vertices == 0) return;
  // The segment checks: edges bucketed about one per cell; the margin covers
  // the rounding of the cells' bounds and of the interpolation at these
  // magnitudes.
  const int side = std::clamp(static_cast<int>(std::ceil(std::sqrt(double(vertices)))), 1, 1024);
  const geometry::BucketGrid grid = geometry::BucketGrid::Over(box, side, side);
  edges_ = EdgeIndex2d(set, grid,
                       1e-7 * std::max(grid.cw, grid.ch) + geometry::RoundingSlack(Magnitude(box)));
}

const std::vector<std::uint32_t>* ShortestPaths2d::Mutual(std::uint32_t i) const {
  if (!mutual_once_) return nullptr;
  std::call_once(mutual_once_[i], [&] {
    if (mutual_entries_.load(std::memory_order_relaxed) >= mutual_budget_) return;  // full
    const std::vector<std::uint32_t> list = MutualScan(i);
    if (mutual_entries_.fetch_add(list.size()) + list.size() > mutual_budget_) {
      mutual_entries_.fetch_sub(list.size());
      return;
    }
    mutual_[i] = std::move(list);
    mutual_kept_[i] = 1;
  });
  return mutual_kept_[i] != 0 ? &mutual_[i] : nullptr;
}

std::vector<std::uint32_t> ShortestPaths2d::MutualScan(std::uint32_t i) const {
  // The floating-point filter on every corner at once, the exact test on
  // the few it leaves; the list is written without a branch on the filter's
  // answer, true for a small share of corners in no order a predictor follows.
  const auto n = static_cast<std::uint32_t>(corners_.size());
  const internal::CornerColumns columns{
      columns_.x.data(),  columns_.y.data(),  columns_.ux.data(),     columns_.uy.data(),
      columns_.vx.data(), columns_.vy.data(), columns_.usable.data(), n};
  std::vector<std::uint8_t> code(n);
  internal::MutualTangentCodes(columns, i, code.data());
  std::vector<std::uint32_t> list(n);
  std::uint32_t count = 0;
  const Corner& c = corners_[i];
  for (std::uint32_t j = 0; j < n; ++j) {
    if (code[j] != internal::kUndecided) {
      list[count] = j;
      count += code[j];
    } else if (j != i && corners_[j].usable && Tangent(c, corners_[j].at) &&
               Tangent(corners_[j], c.at)) {
      list[count++] = j;
    }
  }
  list.resize(count);
  list.shrink_to_fit();
  return list;
}

bool ShortestPaths2d::Tangent(const Corner& c, const Point2& p) {
  // A shortest path turning at c keeps both of c's edges on one side of
  // each of its segments there (Rohnert's tangent condition).
  return Orientation(p, c.at, c.prev) * Orientation(p, c.at, c.next) >= 0;
}

int ShortestPaths2d::Side(const Point2& from, const Corner& c) {
  const int a = Orientation(from, c.at, c.prev);
  return a != 0 ? a : Orientation(from, c.at, c.next);
}

ExactPath ShortestPaths2d::Shortest(const geometry::Box2& bounds, const Point2& start,
                                    const Point2& goal, const geometry::Deadline& deadline) const {
  ExactPath out;
  out.complete_to = 4 * eta_;
  if (edges_.Clear(start, goal)) {
    out.status = PlanStatus::kFound;
    out.path = {start, goal};
    out.length = Dist(start, goal);
    return out;
  }
  if (corners_.size() <= ellipse_from_) {
    bool every_corner = false;
    return ShortestWithin(bounds, start, goal, deadline, kInfinity, &every_corner);
  }
  // Every turning point c of a path of length L lies in the ellipse
  // |start c| + |c goal| <= L. So a search among the corners of the ellipse
  // of length `limit` that finds a path no longer than `limit` has found
  // the shortest of all; otherwise the ellipse grows (its excess over the
  // distance four times over), up to every corner.
  const double d = Dist(start, goal);
  std::size_t expanded = 0;
  for (double excess = 0.04 * d;; excess *= 4) {
    const double limit = d + excess;
    bool every_corner = false;
    ExactPath r = ShortestWithin(bounds, start, goal, deadline, limit, &every_corner);
    expanded += r.expanded;
    r.expanded = expanded;
    if (every_corner || r.status == PlanStatus::kTimeout ||
        r.status == PlanStatus::kLimitExceeded ||
        (r.status == PlanStatus::kFound && r.length <= limit)) {
      return r;
    }
  }
}

ExactPath ShortestPaths2d::ShortestWithin(const geometry::Box2& bounds, const Point2& start,
                                          const Point2& goal, const geometry::Deadline& deadline,
                                          double limit, bool* every_corner) const {
  ExactPath out;
  out.complete_to = 4 * eta_;
  constexpr std::uint32_t kNone = UINT32_MAX;
  // The ellipse and the entries' f are tested with a margin over the
  // rounding of the sums of distances.
  const double bound = limit * (1 + 1e-9);
  std::vector<const Corner*> nodes;
  std::vector<std::uint32_t> node_of(corners_.size(), kNone), corner_of;
  bool all = true;  // no corner left out by the limit
  for (std::uint32_t i = 0; i < corners_.size(); ++i) {
    const Corner& c = corners_[i];
    if (!c.usable || !geometry::Contains(bounds, c.turn)) continue;
    if (Dist(start, c.turn) + Dist(c.turn, goal) > bound) {
      all = false;
      continue;
    }
    node_of[i] = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back(&c);
    corner_of.push_back(i);
  }
  // The search among every corner is not bounded (its answer is final).
  *every_corner = all;
  const double prune = all ? kInfinity : bound;
  const auto n = static_cast<std::uint32_t>(nodes.size());
  const std::uint32_t s = n, t = n + 1;
  auto pos = [&](std::uint32_t k) { return k < n ? nodes[k]->turn : k == s ? start : goal; };
  auto at = [&](std::uint32_t k) { return k < n ? nodes[k]->at : k == s ? start : goal; };
  std::vector<double> g(n + 2, kInfinity), best(n + 2, kInfinity);
  std::vector<std::uint32_t> parent(n + 2, kNone), closed_list;
  std::vector<char> closed(n + 2, 0);
  // The candidate parents of a node whose edge once failed: (g through the
  // parent, parent) as a min-heap, made from the closed nodes at its first
  // failure and kept up by every later offer, so a failure costs a heap
  // step, not a scan of the closed nodes (on maze-like scenes most
  // candidate edges fail, and rescanning made that quadratic per node).
  struct Candidate {
    double g;
    std::uint32_t from;
    bool operator<(const Candidate& o) const { return g > o.g; }
  };
  std::vector<std::vector<Candidate>> candidates(n + 2);
  std::vector<char> kept(n + 2, 0);  // whether the node's candidates are kept
  std::size_t kept_entries = 0;
  struct Entry {
    double f;
    std::uint32_t node, from;
    bool operator<(const Entry& o) const { return f > o.f; }
  };
  std::priority_queue<Entry> open;
  std::vector<signed char> side(n + 2, 0);  // of a closed corner: Side(its parent, it)
  // Whether the edge from closed c to w can lie on a shortest path: taut at
  // c (a shortest path that reached c bends round its corner, so it turns
  // towards the side the corner lies on, or goes straight on; one turning
  // away could be cut short) and tangent to the corners at both ends
  // (Rohnert). The cheapest test first.
  auto taut = [&](std::uint32_t c, const Point2& q) {
    const int turn = Orientation(at(parent[c]), nodes[c]->at, q);
    return turn == 0 || side[c] == 0 || turn == side[c];
  };
  auto candidate = [&](std::uint32_t c, std::uint32_t w) {
    const Point2 q = at(w);
    if (c != s && (!taut(c, q) || !Tangent(*nodes[c], q))) return false;
    return w >= n || Tangent(*nodes[w], at(c));
  };
  // A* with lazy edges and dominance: w keeps one open entry, its best
  // candidate parent among the closed nodes; only a better one is pushed. An
  // edge is checked exactly when its entry comes off the list; when it fails,
  // w's best remaining candidate among the closed nodes takes its place, so
  // no candidate is lost and the first entry of w that holds is optimal.
  // tangent (std::true_type): c and w are known to be mutually tangent
  // (Mutual), so only tautness is left to test.
  auto offer = [&](std::uint32_t c, std::uint32_t w, auto tangent) {
    const double ng = g[c] + Dist(pos(c), pos(w));
    if (!(ng < best[w]) && !kept[w]) return;
    if constexpr (decltype(tangent)::value) {
      if (!taut(c, at(w))) return;
    } else if (!candidate(c, w)) {
      return;
    }
    if (kept[w]) {
      candidates[w].push_back({ng, c});
      std::push_heap(candidates[w].begin(), candidates[w].end());
      ++kept_entries;
    }
    if (!(ng < best[w])) return;
    const double f = ng + Dist(pos(w), goal);
    if (f > prune) return;  // no path through it fits the ellipse
    best[w] = ng;
    open.push({f, w, c});
  };
  // From a corner whose mutually tangent corners are known, only those.
  auto expand = [&](std::uint32_t v) {
    const std::vector<std::uint32_t>* mutual = v < n ? Mutual(corner_of[v]) : nullptr;
    if (mutual == nullptr) {
      for (std::uint32_t w = 0; w < n; ++w) {
        if (!closed[w]) offer(v, w, std::false_type{});
      }
    } else {
      for (const std::uint32_t j : *mutual) {
        const std::uint32_t w = node_of[j];
        if (w != kNone && !closed[w]) offer(v, w, std::true_type{});
      }
    }
    offer(v, t, std::false_type{});
  };
  // After the edge from `from` to w failed: w's best remaining candidate
  // takes its place on the open list.
  auto replace = [&](std::uint32_t w, std::uint32_t from, double failed_g) {
    std::vector<Candidate>& heap = candidates[w];
    if (!kept[w]) {
      kept[w] = 1;
      for (const std::uint32_t c : closed_list) {
        if (c != from && candidate(c, w)) heap.push_back({g[c] + Dist(pos(c), pos(w)), c});
      }
      std::make_heap(heap.begin(), heap.end());
      kept_entries += heap.size();
    } else {
      // The failed parent is the top, or tied with it.
      std::vector<Candidate> tied;
      while (!heap.empty() && heap.front().from != from && !(heap.front().g > failed_g)) {
        tied.push_back(heap.front());
        std::pop_heap(heap.begin(), heap.end());
        heap.pop_back();
      }
      if (!heap.empty() && heap.front().from == from) {
        std::pop_heap(heap.begin(), heap.end());
        heap.pop_back();
        --kept_entries;
      }
      for (const Candidate& c : tied) {
        heap.push_back(c);
        std::push_heap(heap.begin(), heap.end());
      }
    }
    best[w] = heap.empty() ? kInfinity : heap.front().g;
    if (!heap.empty()) open.push({best[w] + Dist(pos(w), goal), w, heap.front().from});
  };
  g[s] = 0;
  parent[s] = s;
  closed[s] = 1;
  closed_list.push_back(s);
  expand(s);
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    const std::uint32_t w = top.node, from = top.from;
    if (closed[w]) continue;
    // Stale (a better candidate came since): if that one fails, the
    // replacement finds this one again.
    const double ng = g[from] + Dist(pos(from), pos(w));
    if (ng > best[w]) continue;
    if (!edges_.Clear(pos(from), pos(w))) {
      replace(w, from, ng);
      if (deadline.Expired()) {
        out.status = PlanStatus::kTimeout;
        return out;
      }
      if (open.size() + kept_entries > kMaxOpen) {
        out.status = PlanStatus::kLimitExceeded;
        return out;
      }
      continue;
    }
    closed[w] = 1;
    g[w] = ng;
    parent[w] = from;
    if (w < n) side[w] = static_cast<signed char>(Side(at(from), *nodes[w]));
    closed_list.push_back(w);
    ++out.expanded;
    if (deadline.Expired()) {  // an expansion costs O(V): the clock is cheap beside it
      out.status = PlanStatus::kTimeout;
      return out;
    }
    if (w == t) break;
    expand(w);
    if (open.size() + kept_entries > kMaxOpen) {
      out.status = PlanStatus::kLimitExceeded;
      return out;
    }
  }
  if (!closed[t]) return out;
  out.status = PlanStatus::kFound;
  for (std::uint32_t k = t;; k = parent[k]) {
    out.path.push_back(pos(k));
    if (k == s) break;
  }
  std::reverse(out.path.begin(), out.path.end());
  out.length = Length(out.path);
  return out;
}

std::vector<Point2> ShortestPaths2d::Tighten(std::vector<Point2> path,
                                             const geometry::Deadline& deadline) const {
  std::vector<Point2> chain;
  for (int pass = 0; pass < kMaxPasses && path.size() > 2; ++pass) {
    bool changed = false;
    for (std::size_t i = 1; i + 1 < path.size();) {
      if (deadline.Expired()) return path;
      const Point2 a = path[i - 1], b = path[i], c = path[i + 1];
      if (edges_.Clear(a, c)) {
        path.erase(path.begin() + std::ptrdiff_t(i));
        changed = true;
        continue;
      }
      if (TautChain(a, b, c, chain)) {
        path.erase(path.begin() + std::ptrdiff_t(i));
        path.insert(path.begin() + std::ptrdiff_t(i), chain.begin(), chain.end());
        i += chain.size();
        changed = true;
        continue;
      }
      ++i;
    }
    if (!changed) break;
  }
  return path;
}

bool ShortestPaths2d::TautChain(const Point2& a, const Point2& b, const Point2& c,
                                std::vector<Point2>& chain) const {
  chain.clear();
  const int turn = Orientation(a, b, c);
  if (turn == 0) return false;
  // The corners in the closed triangle abc, a corner on its third side ac
  // too (touching ac, it blocks it), and the chain over their turning points
  // (a corner on ac bends the chain only through its turning point, off ac).
  // Obstacles enter the triangle only through ac, as ab and bc are free, so
  // the chain around these corners sweeps none.
  std::vector<Point2> points = {a, c};
  std::vector<const Corner*> of = {nullptr, nullptr};
  const geometry::Box2 box{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}),
                           std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y})};
  for (const Corner& k : corners_) {
    const Point2& p = k.at;
    if (!geometry::Contains(box, p) || p == a || p == c) continue;
    if (Orientation(a, b, p) * turn >= 0 && Orientation(b, c, p) * turn >= 0 &&
        Orientation(c, a, p) * turn >= 0) {
      points.push_back(k.turn);
      of.push_back(&k);
    }
  }
  if (points.size() == 2) return false;
  const std::vector<std::uint32_t> hull = Hull(points);  // counter-clockwise
  const auto ia = std::find(hull.begin(), hull.end(), 0u) - hull.begin();
  const auto ic = std::find(hull.begin(), hull.end(), 1u) - hull.begin();
  const auto h = static_cast<std::ptrdiff_t>(hull.size());
  if (ia == h || ic == h) return false;
  // The arc from a to c on b's side (the other one is the side ac): the hull
  // runs counter-clockwise, so backwards from a when b is left of a->c (a, b,
  // c clockwise), forwards when it is right.
  const bool backwards = turn < 0;
  std::vector<Point2> turns;
  for (std::ptrdiff_t k = ia;;) {
    k = backwards ? (k + h - 1) % h : (k + 1) % h;
    if (k == ic) break;
    const Corner* corner = of[hull[std::size_t(k)]];
    if (corner == nullptr || !corner->usable) return false;
    if (turns.empty() || turns.back() != corner->turn) turns.push_back(corner->turn);
  }
  if (turns.empty()) return false;
  // Kept only when exactly free and shorter.
  Point2 from = a;
  double length = 0;
  for (const Point2& p : turns) {
    if (!edges_.Clear(from, p)) return false;
    length += Dist(from, p);
    from = p;
  }
  if (!edges_.Clear(from, c)) return false;
  length += Dist(from, c);
  if (!(length < Dist(a, b) + Dist(b, c))) return false;
  chain = std::move(turns);
  return true;
}

}  // namespace cspace::planner
