#pragma once
// Exact geometric predicates on double coordinates.
//
// Each predicate first evaluates its determinant in floating point and
// accepts the sign when it exceeds a forward error bound (Shewchuk, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates",
// 1997, bound ccwerrboundA plus an absolute term for underflow). Otherwise it
// falls back to exact arithmetic (CGAL::Mpzf, in predicates_2d.cpp). The
// answer is therefore always the sign of the exact determinant of the given
// doubles: topology never depends on an epsilon.

#include <algorithm>
#include <cmath>

#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

namespace detail {
// (3 + 16 eps) eps with eps = 2^-53, Shewchuk's ccwerrboundA.
inline constexpr double kTwoProductErrorBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
// Covers products that underflowed (absolute error at most 2^-1074 each).
inline constexpr double kUnderflowGuard = 0x1p-1000;

int CrossSignExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
int DotSignExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

inline int FilteredSign(double l, double r, double value) {
  const double bound = kTwoProductErrorBound * (std::fabs(l) + std::fabs(r)) + kUnderflowGuard;
  if (value > bound) return 1;
  if (-value > bound) return -1;
  return 0x7fff;  // undecided: the caller goes exact
}
}  // namespace detail

// Sign of the cross product (b - a) x (d - c): +1 when d - c points to the
// left of b - a, -1 to the right, 0 when parallel. O(1), exact.
inline int CrossSign(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double l = (b.x - a.x) * (d.y - c.y);
  const double r = (b.y - a.y) * (d.x - c.x);
  const int s = detail::FilteredSign(l, r, l - r);
  return s != 0x7fff ? s : detail::CrossSignExact(a, b, c, d);
}

// Sign of the dot product (b - a) . (d - c). O(1), exact.
inline int DotSign(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double l = (b.x - a.x) * (d.x - c.x);
  const double r = (b.y - a.y) * (d.y - c.y);
  const int s = detail::FilteredSign(l, r, l + r);
  return s != 0x7fff ? s : detail::DotSignExact(a, b, c, d);
}

// +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 when collinear.
inline int Orientation(const Point2& a, const Point2& b, const Point2& c) {
  return CrossSign(a, b, a, c);
}

// 0 when the direction of b - a has polar angle in [0, pi), 1 in [pi, 2 pi).
inline int DirectionHalf(const Point2& a, const Point2& b) {
  return (b.y > a.y || (b.y == a.y && b.x > a.x)) ? 0 : 1;
}

// Exact comparison of the polar angles in [0, 2 pi) of the directions a0->a1
// and b0->b1: negative when the first is smaller, 0 when they are equal.
inline int ComparePolarAngle(const Point2& a0, const Point2& a1, const Point2& b0,
                             const Point2& b1) {
  const int ha = DirectionHalf(a0, a1), hb = DirectionHalf(b0, b1);
  if (ha != hb) return ha - hb;
  return -CrossSign(a0, a1, b0, b1);
}

// True when p lies in the axis-aligned box spanned by a and b (closed).
inline bool InBox(const Point2& p, const Point2& a, const Point2& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// True when p lies on the closed segment ab. Exact.
inline bool OnSegment(const Point2& p, const Point2& a, const Point2& b) {
  return InBox(p, a, b) && Orientation(a, b, p) == 0;
}

enum class SegmentContact {
  kNone,     // disjoint
  kCross,    // interiors cross in one point
  kTouch,    // one point in common, an endpoint of at least one of them
  kOverlap,  // collinear with more than one point in common
};

// How the closed segments ab and cd meet; both must be non-degenerate. Exact.
SegmentContact ClassifySegments(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

enum class PointLocation { kOutside, kBoundary, kInside };

// Where p lies relative to the closed region bounded by a simple ring (either
// orientation). O(n), exact (winding number with orientation predicates).
PointLocation LocatePoint(const Point2& p, const Ring& ring);

}  // namespace cspace::geometry
