#include "ring_sweep_2d.h"

#include <algorithm>
#include <cstdint>
#include <set>

#include "cspace/geometry/assert.h"

namespace cspace::geometry::internal {
namespace {

bool Allowed(const RingEdge& e, const RingEdge& f, SegmentContact contact) {
  if (contact != SegmentContact::kTouch || e.ring != f.ring) return false;
  const int n = e.ring_size;
  return (e.index + 1) % n == f.index || (f.index + 1) % n == e.index;
}

// Strict weak order "s lies below t" on edges that both span the sweep line
// and do not cross. The later-starting edge's left endpoint is located
// against the earlier edge; ties (an endpoint on the other edge) fall back to
// the other endpoint, and collinear overlaps (always a forbidden contact) to
// the index so the order stays strict.
class BelowOrder {
 public:
  explicit BelowOrder(const std::vector<RingEdge>& seg) : seg_(&seg) {}
  bool operator()(int s, int t) const {
    if (s == t) return false;
    const RingEdge& a = (*seg_)[s];
    const RingEdge& b = (*seg_)[t];
    if (!LexLess(a.left, b.left)) {
      int o = Orientation(b.left, b.right, a.left);
      if (o == 0) o = Orientation(b.left, b.right, a.right);
      return o == 0 ? s < t : o < 0;
    }
    int o = Orientation(a.left, a.right, b.left);
    if (o == 0) o = Orientation(a.left, a.right, b.right);
    return o == 0 ? s < t : o > 0;
  }

 private:
  const std::vector<RingEdge>* seg_;
};

// An event as one code: edge * 2 + 1 inserts the edge at its left endpoint,
// edge * 2 removes it at its right one.
using Event = std::uint32_t;
int EdgeOf(Event e) { return static_cast<int>(e >> 1); }
bool Inserts(Event e) { return (e & 1) != 0; }

}  // namespace

std::optional<EdgeContact> FindForbiddenContact(const std::vector<RingEdge>& edges) {
  CSPACE_ASSERT(edges.size() < (std::size_t{1} << 31));
  auto at = [&](Event e) -> const Point2& {
    return Inserts(e) ? edges[EdgeOf(e)].left : edges[EdgeOf(e)].right;
  };
  std::vector<Event> events;
  events.reserve(2 * edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    CSPACE_ASSERT(LexLess(edges[i].left, edges[i].right));
    events.push_back(static_cast<Event>(2 * i + 1));
    events.push_back(static_cast<Event>(2 * i));
  }
  // Removals precede insertions at one point.
  std::sort(events.begin(), events.end(), [&](Event a, Event b) {
    if (LexLess(at(a), at(b))) return true;
    if (LexLess(at(b), at(a))) return false;
    return !Inserts(a) && Inserts(b);
  });

  auto check = [&](int s, int t) -> std::optional<EdgeContact> {
    const SegmentContact c =
        ClassifySegments(edges[s].left, edges[s].right, edges[t].left, edges[t].right);
    if (c == SegmentContact::kNone || Allowed(edges[s], edges[t], c)) return std::nullopt;
    return EdgeContact{std::min(s, t), std::max(s, t), c};
  };

  // Edges that meet at an event point where one ends and another starts are
  // never both in the status, so contacts among the edges incident to one
  // point are checked here, pairwise (two edges per point in a simple ring).
  auto check_incident = [&](size_t first, size_t last) -> std::optional<EdgeContact> {
    for (size_t i = first; i < last; ++i) {
      for (size_t k = i + 1; k < last; ++k) {
        if (auto hit = check(EdgeOf(events[i]), EdgeOf(events[k]))) return hit;
      }
    }
    return std::nullopt;
  };

  std::set<int, BelowOrder> status{BelowOrder(edges)};
  std::vector<std::set<int, BelowOrder>::iterator> where(edges.size(), status.end());
  size_t group_end = 0;
  for (size_t e = 0; e < events.size(); ++e) {
    const int edge = EdgeOf(events[e]);
    if (e == group_end) {
      while (group_end < events.size() && at(events[group_end]) == at(events[e])) ++group_end;
      if (auto hit = check_incident(e, group_end)) return hit;
    }
    if (Inserts(events[e])) {
      auto it = status.insert(edge).first;
      where[edge] = it;
      if (auto up = std::next(it); up != status.end()) {
        if (auto hit = check(edge, *up)) return hit;
      }
      if (it != status.begin()) {
        if (auto hit = check(edge, *std::prev(it))) return hit;
      }
    } else {
      auto it = where[edge];
      CSPACE_ASSERT(it != status.end());
      auto up = std::next(it);
      const bool has_below = it != status.begin();
      auto below = has_below ? std::prev(it) : status.end();
      status.erase(it);
      if (has_below && up != status.end()) {
        if (auto hit = check(*below, *up)) return hit;
      }
    }
  }
  return std::nullopt;
}

}  // namespace cspace::geometry::internal
