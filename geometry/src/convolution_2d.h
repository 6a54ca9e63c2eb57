#pragma once
// Internal: the convolution of two polygon boundaries as oriented segments.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/types_2d.h"
#include "sum_point_2d.h"

namespace cspace::geometry::internal {

// A directed segment; the region on its left gains +1 winding. Endpoints
// are exact (sums of two doubles).
struct OrientedSegment {
  SumPoint from;
  SumPoint to;
};

// The box of the segments' rounded endpoints; inverted (x0 = +inf) when empty.
inline Box2 SegmentsBox(const std::vector<OrientedSegment>& segments) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Box2 box{kInf, kInf, -kInf, -kInf};
  for (const OrientedSegment& s : segments) {
    box.x0 = std::min({box.x0, s.from.x, s.to.x});
    box.y0 = std::min({box.y0, s.from.y, s.to.y});
    box.x1 = std::max({box.x1, s.from.x, s.to.x});
    box.y1 = std::max({box.y1, s.from.y, s.to.y});
  }
  return box;
}

// The convolution of ring p (of polygon P) with ring q (of polygon Q). Both
// rings must have their polygon's interior on the left (outer
// counter-clockwise, holes clockwise) and no collinear vertices.
//
// Lee, Kim & Elber, "Polynomial/Rational Approximation of Minkowski Sum
// Boundary Curves", §3.3.1: an edge of one ring is paired with every vertex of
// the other whose Gauss-map arc contains the edge's direction; the segment
// is the edge translated by the vertex, reversed when the vertex is concave
// (its arc runs clockwise), which keeps every convolution loop consistently
// oriented. Ties between parallel edges are broken by a symbolic rotation of
// P by +epsilon: an edge of P takes arcs as [lo, hi), an edge of Q as
// (lo, hi], so the segments close into cycles. All arc tests are exact, and
// so are the segments' endpoints a_i + b_j (TwoSum). O(|p| * |q|).
//
// Adds the full convolution's segment count to `full` and, when `reduced` is
// given, appends the reduced convolution (Behar & Lien: only the pairs with a
// convex vertex; not closed cycles, but a superset of the sum's boundary) to
// *reduced. The full convolution itself is not stored: FullConvolution
// enumerates it where it is needed. Stops and returns false when `full`
// would exceed max_segments or the deadline passes (checked every 256 edges).
bool AppendReducedConvolution(const Ring& p, const Ring& q, std::size_t max_segments,
                              const Deadline& deadline, std::size_t& full,
                              std::vector<OrientedSegment>* reduced);

// The arc of directions swept at a vertex, as the counter-clockwise open
// interval (lo, hi) of less than pi: lo -> hi are the directions of the
// incoming and outgoing edges at a convex vertex, outgoing and incoming at a
// concave one. Each direction is held as a pair of points.
struct ConvolutionArc {
  Point2 lo_from, lo_to, hi_from, hi_to;
  bool concave;
};

// The segments whose winding numbers decide the faces a reduced convolution
// leaves open, without storing them: the full convolutions of ring pairs
// (the same segments AppendReducedConvolution counts), found by the
// vertices' heights, and segments given as they are. The rings must outlive
// it. Memory O(vertices + given segments).
class FullConvolution {
 public:
  void AddRings(const Ring& p, const Ring& q);
  void AddSegments(std::vector<OrientedSegment> segments);

  // Calls f on every segment whose exact y-range meets [y - err, y + err],
  // and on some others: every given segment, and ring pairs' segments that
  // come within a rounding margin. O(n log m + segments near the row) for
  // rings of n and m vertices.
  void ForEachNearRow(double y, double err,
                      const std::function<void(const OrientedSegment&)>& f) const;

 private:
  // Edges of one ring against the vertices of the other, the vertices by y.
  struct Side {
    const Ring* edges;
    const Ring* vertices;
    bool closed_low;  // edges of P: see the convolution's tie rule
    std::vector<ConvolutionArc> arcs;
    std::vector<std::pair<double, std::uint32_t>> by_y;
  };
  std::vector<Side> sides_;
  std::vector<OrientedSegment> segments_;
  double max_abs_y_ = 0;  // of a sum's endpoint, over the ring pairs
};

}  // namespace cspace::geometry::internal
