#include "convolution_2d.h"

#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry::internal {
namespace {

// The arc of directions swept at a vertex, as the counter-clockwise open
// interval (lo, hi) of less than pi: lo -> hi are the directions of the
// incoming and outgoing edges at a convex vertex, outgoing and incoming at a
// concave one. Each direction is held as a pair of points.
struct Arc {
  Point2 lo_from, lo_to, hi_from, hi_to;
  bool concave;
};

Arc VertexArc(const Ring& r, size_t i) {
  const size_t n = r.size();
  const Point2& prev = r[(i + n - 1) % n];
  const Point2& v = r[i];
  const Point2& next = r[(i + 1) % n];
  const bool concave = Orientation(prev, v, next) < 0;
  return concave ? Arc{v, next, prev, v, true} : Arc{prev, v, v, next, false};
}

bool SameDirection(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return CrossSign(a, b, c, d) == 0 && DotSign(a, b, c, d) > 0;
}

// Is the direction e0 -> e1 strictly inside the arc (lo, hi)? The arc is
// shorter than pi, so two cross-product signs decide it.
bool StrictlyInside(const Arc& arc, const Point2& e0, const Point2& e1) {
  return CrossSign(arc.lo_from, arc.lo_to, e0, e1) > 0 &&
         CrossSign(e0, e1, arc.hi_from, arc.hi_to) > 0;
}

void Emit(const SumPoint& from, const SumPoint& to, std::vector<OrientedSegment>& out) {
  if (!(from == to)) out.push_back({from, to});
}

// Edges of `edges` against vertices of `vertices`. closed_low: the arc is
// taken as [lo, hi) (edges of P) rather than (lo, hi] (edges of Q).
bool PairEdgesWithVertices(const Ring& edges, const Ring& vertices, bool closed_low, bool reduced,
                           std::size_t max_segments, const Deadline& deadline,
                           std::vector<OrientedSegment>& out) {
  const size_t n = edges.size(), m = vertices.size();
  std::vector<Arc> arcs(m);
  for (size_t j = 0; j < m; ++j) arcs[j] = VertexArc(vertices, j);
  for (size_t i = 0; i < n; ++i) {
    if (out.size() > max_segments || ((i & 255) == 0 && deadline.Expired())) return false;
    const Point2& e0 = edges[i];
    const Point2& e1 = edges[(i + 1) % n];
    for (size_t j = 0; j < m; ++j) {
      const Arc& arc = arcs[j];
      if (reduced && arc.concave) continue;
      const bool hit = StrictlyInside(arc, e0, e1) ||
                       (closed_low ? SameDirection(arc.lo_from, arc.lo_to, e0, e1)
                                   : SameDirection(arc.hi_from, arc.hi_to, e0, e1));
      if (!hit) continue;
      const Point2& v = vertices[j];
      if (arc.concave) {
        Emit(Sum(e1, v), Sum(e0, v), out);
      } else {
        Emit(Sum(e0, v), Sum(e1, v), out);
      }
    }
  }
  return true;
}

}  // namespace

bool AppendConvolution(const Ring& p, const Ring& q, bool reduced, std::size_t max_segments,
                       const Deadline& deadline, std::vector<OrientedSegment>& out) {
  return PairEdgesWithVertices(p, q, /*closed_low=*/true, reduced, max_segments, deadline, out) &&
         PairEdgesWithVertices(q, p, /*closed_low=*/false, reduced, max_segments, deadline, out) &&
         out.size() <= max_segments;
}

}  // namespace cspace::geometry::internal
