#include "ring_sweep_2d.h"

#include <algorithm>
#include <set>

#include "cspace/geometry/assert.h"

namespace cspace::geometry::internal {
namespace {

struct Oriented {
  Point2 left;   // lexicographically smaller endpoint
  Point2 right;  // lexicographically larger endpoint
};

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
  explicit BelowOrder(const std::vector<Oriented>& seg) : seg_(&seg) {}
  bool operator()(int s, int t) const {
    if (s == t) return false;
    const Oriented& a = (*seg_)[s];
    const Oriented& b = (*seg_)[t];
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
  const std::vector<Oriented>* seg_;
};

struct Event {
  Point2 at;
  bool insert;  // false: removal; removals precede insertions at one point
  int edge;
};

}  // namespace

std::optional<EdgeContact> FindForbiddenContact(const std::vector<RingEdge>& edges) {
  std::vector<Oriented> seg(edges.size());
  std::vector<Event> events;
  events.reserve(2 * edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const RingEdge& e = edges[i];
    CSPACE_ASSERT(!(e.from == e.to));
    const bool forward = LexLess(e.from, e.to);
    seg[i] = forward ? Oriented{e.from, e.to} : Oriented{e.to, e.from};
    events.push_back({seg[i].left, true, static_cast<int>(i)});
    events.push_back({seg[i].right, false, static_cast<int>(i)});
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (LexLess(a.at, b.at)) return true;
    if (LexLess(b.at, a.at)) return false;
    return !a.insert && b.insert;
  });

  auto check = [&](int s, int t) -> std::optional<EdgeContact> {
    const SegmentContact c = ClassifySegments(seg[s].left, seg[s].right, seg[t].left, seg[t].right);
    if (c == SegmentContact::kNone || Allowed(edges[s], edges[t], c)) return std::nullopt;
    return EdgeContact{std::min(s, t), std::max(s, t), c};
  };

  // Edges that meet at an event point where one ends and another starts are
  // never both in the status, so contacts among the edges incident to one
  // point are checked here, pairwise (two edges per point in a simple ring).
  auto check_incident = [&](size_t first, size_t last) -> std::optional<EdgeContact> {
    for (size_t i = first; i < last; ++i) {
      for (size_t k = i + 1; k < last; ++k) {
        if (auto hit = check(events[i].edge, events[k].edge)) return hit;
      }
    }
    return std::nullopt;
  };

  std::set<int, BelowOrder> status{BelowOrder(seg)};
  std::vector<std::set<int, BelowOrder>::iterator> where(edges.size(), status.end());
  size_t group_end = 0;
  for (size_t e = 0; e < events.size(); ++e) {
    const Event& ev = events[e];
    if (e == group_end) {
      while (group_end < events.size() && events[group_end].at == ev.at) ++group_end;
      if (auto hit = check_incident(e, group_end)) return hit;
    }
    if (ev.insert) {
      auto it = status.insert(ev.edge).first;
      where[ev.edge] = it;
      if (auto up = std::next(it); up != status.end()) {
        if (auto hit = check(ev.edge, *up)) return hit;
      }
      if (it != status.begin()) {
        if (auto hit = check(ev.edge, *std::prev(it))) return hit;
      }
    } else {
      auto it = where[ev.edge];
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
