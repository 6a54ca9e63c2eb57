#pragma once
// Internal: the convolution of two polygon boundaries as oriented segments.

#include <algorithm>
#include <cstddef>
#include <limits>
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

// Appends the convolution of ring p (of polygon P) with ring q (of polygon
// Q) to out. Both rings must have their polygon's interior on the left
// (outer counter-clockwise, holes clockwise) and no collinear vertices.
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
// reduced: keep only the pairs with a convex vertex (Behar & Lien's reduced
// convolution): not closed cycles, but a superset of the sum's boundary.
// Stops and returns false when `out` would exceed max_segments or the
// deadline passes (checked every 256 edges).
bool AppendConvolution(const Ring& p, const Ring& q, bool reduced, std::size_t max_segments,
                       const Deadline& deadline, std::vector<OrientedSegment>& out);

}  // namespace cspace::geometry::internal
