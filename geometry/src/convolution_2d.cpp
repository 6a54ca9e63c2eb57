#include "convolution_2d.h"

#include <algorithm>
#include <cmath>

#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry::internal {
namespace {

ConvolutionArc VertexArc(const Ring& r, size_t i) {
  const size_t n = r.size();
  const Point2& prev = r[(i + n - 1) % n];
  const Point2& v = r[i];
  const Point2& next = r[(i + 1) % n];
  const bool concave = Orientation(prev, v, next) < 0;
  return concave ? ConvolutionArc{v, next, prev, v, true} : ConvolutionArc{prev, v, v, next, false};
}

std::vector<ConvolutionArc> VertexArcs(const Ring& r) {
  std::vector<ConvolutionArc> arcs(r.size());
  for (size_t j = 0; j < r.size(); ++j) arcs[j] = VertexArc(r, j);
  return arcs;
}

bool SameDirection(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return CrossSign(a, b, c, d) == 0 && DotSign(a, b, c, d) > 0;
}

// Is the direction e0 -> e1 strictly inside the arc (lo, hi)? The arc is
// shorter than pi, so two cross-product signs decide it.
bool StrictlyInside(const ConvolutionArc& arc, const Point2& e0, const Point2& e1) {
  return CrossSign(arc.lo_from, arc.lo_to, e0, e1) > 0 &&
         CrossSign(e0, e1, arc.hi_from, arc.hi_to) > 0;
}

// Does the edge e0 -> e1 pair with the arc's vertex? closed_low: the arc is
// taken as [lo, hi) (edges of P) rather than (lo, hi] (edges of Q).
bool Pairs(const ConvolutionArc& arc, const Point2& e0, const Point2& e1, bool closed_low) {
  return StrictlyInside(arc, e0, e1) ||
         (closed_low ? SameDirection(arc.lo_from, arc.lo_to, e0, e1)
                     : SameDirection(arc.hi_from, arc.hi_to, e0, e1));
}

// The pair's segment: the edge moved by the vertex, reversed at a concave one.
OrientedSegment PairSegment(const ConvolutionArc& arc, const Point2& e0, const Point2& e1,
                            const Point2& v) {
  const SumPoint a = Sum(e0, v), b = Sum(e1, v);
  return arc.concave ? OrientedSegment{b, a} : OrientedSegment{a, b};
}

// The edges of `edges` against the vertices of `vertices` (their arcs):
// counts the full convolution's segments and appends the reduced ones (the
// convex vertices') to `reduced` when given.
bool PairEdgesWithVertices(const Ring& edges, const std::vector<ConvolutionArc>& arcs,
                           const Ring& vertices, bool closed_low, std::size_t max_segments,
                           const Deadline& deadline, std::size_t& full,
                           std::vector<OrientedSegment>* reduced) {
  const size_t n = edges.size(), m = vertices.size();
  for (size_t i = 0; i < n; ++i) {
    if (full > max_segments || ((i & 255) == 0 && deadline.Expired())) return false;
    const Point2& e0 = edges[i];
    const Point2& e1 = edges[(i + 1) % n];
    for (size_t j = 0; j < m; ++j) {
      if (!Pairs(arcs[j], e0, e1, closed_low)) continue;
      const OrientedSegment s = PairSegment(arcs[j], e0, e1, vertices[j]);
      if (s.from == s.to) continue;
      ++full;
      if (reduced != nullptr && !arcs[j].concave) reduced->push_back(s);
    }
  }
  return true;
}

}  // namespace

bool AppendReducedConvolution(const Ring& p, const Ring& q, std::size_t max_segments,
                              const Deadline& deadline, std::size_t& full,
                              std::vector<OrientedSegment>* reduced) {
  return PairEdgesWithVertices(p, VertexArcs(q), q, /*closed_low=*/true, max_segments, deadline,
                               full, reduced) &&
         PairEdgesWithVertices(q, VertexArcs(p), p, /*closed_low=*/false, max_segments, deadline,
                               full, reduced) &&
         full <= max_segments;
}

void FullConvolution::AddRings(const Ring& p, const Ring& q) {
  double py = 0, qy = 0;
  for (const Point2& v : p) py = std::max(py, std::fabs(v.y));
  for (const Point2& v : q) qy = std::max(qy, std::fabs(v.y));
  max_abs_y_ = std::max(max_abs_y_, py + qy);
  for (const bool p_edges : {true, false}) {
    Side side{p_edges ? &p : &q, p_edges ? &q : &p, p_edges, {}, {}};
    side.arcs = VertexArcs(*side.vertices);
    for (size_t j = 0; j < side.vertices->size(); ++j) {
      side.by_y.push_back({(*side.vertices)[j].y, static_cast<uint32_t>(j)});
    }
    std::sort(side.by_y.begin(), side.by_y.end());
    sides_.push_back(std::move(side));
  }
}

void FullConvolution::AddSegments(std::vector<OrientedSegment> segments) {
  if (segments_.empty()) {
    segments_ = std::move(segments);
  } else {
    segments_.insert(segments_.end(), segments.begin(), segments.end());
  }
}

void FullConvolution::ForEachNearRow(double y, double err,
                                     const std::function<void(const OrientedSegment&)>& f) const {
  for (const OrientedSegment& s : segments_) f(s);
  // A segment e + v spans [e.y0 + v.y, e.y1 + v.y] exactly; the widening
  // covers the rounding of the bounds below many times over.
  const double slack = err + 0x1p-48 * (std::fabs(y) + max_abs_y_);
  for (const Side& side : sides_) {
    const Ring& edges = *side.edges;
    const size_t n = edges.size();
    for (size_t i = 0; i < n; ++i) {
      const Point2& e0 = edges[i];
      const Point2& e1 = edges[(i + 1) % n];
      const double lo = y - slack - std::max(e0.y, e1.y), hi = y + slack - std::min(e0.y, e1.y);
      auto it =
          std::lower_bound(side.by_y.begin(), side.by_y.end(), std::pair<double, uint32_t>{lo, 0});
      for (; it != side.by_y.end() && it->first <= hi; ++it) {
        const ConvolutionArc& arc = side.arcs[it->second];
        if (!Pairs(arc, e0, e1, side.closed_low)) continue;
        const OrientedSegment s = PairSegment(arc, e0, e1, (*side.vertices)[it->second]);
        if (!(s.from == s.to)) f(s);
      }
    }
  }
}

}  // namespace cspace::geometry::internal
