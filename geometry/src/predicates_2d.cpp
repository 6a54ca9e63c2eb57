#include "cspace/geometry/predicates_2d.h"

#include <cmath>

#include <CGAL/Mpzf.h>

namespace cspace::geometry {
namespace detail {

namespace {

// x - y == s + e exactly (Knuth's TwoSum on x and -y; Shewchuk's Two_Diff);
// e is 0 exactly when the difference is a double. No overflow assumed: an
// infinite s gives a NaN e, never 0.
inline double DiffError(double x, double y, double s) {
  const double bv = x - s;
  const double av = s + bv;
  return (x - av) + (bv - y);
}

// Shewchuk's Grow-Expansion: adds t to the nonoverlapping expansion e[0..n)
// (increasing magnitude), which stays one, one component longer.
inline void Grow(double* e, int& n, double t) {
  for (int i = 0; i < n; ++i) {
    const double s = t + e[i];
    const double bv = s - t;
    e[i] = (t - (s - bv)) + (e[i] - bv);
    t = s;
  }
  e[n++] = t;
}

// A product's rounding error is a double (fma gives it exactly) unless the
// product is near underflow; and no sum of four overflows below 2^1000.
inline bool ProductInRange(double p, double u, double v) {
  const double m = std::fabs(p);
  return (m >= 0x1p-960 && m <= 0x1p1000) || u == 0 || v == 0;
}

// The sign of u1 v1 + sign * u2 v2, exactly, for coordinate differences
// that are doubles: each product split into its double and its exact error
// (fma), the four terms summed as an expansion, whose largest nonzero
// component has the sum's sign. Returns 0x7fff when a product is out of
// range. The case of parallel edges, whose products are often equal.
int ProductSumSign(double u1, double v1, double u2, double v2, double sign) {
  const double p = u1 * v1, q = sign * (u2 * v2);
  if (!ProductInRange(p, u1, v1) || !ProductInRange(q, u2, v2)) return 0x7fff;
  const double ep = std::fma(u1, v1, -p), eq = sign * std::fma(u2, v2, -sign * q);
  double e[4];
  int n = 0;
  Grow(e, n, p);
  Grow(e, n, q);
  Grow(e, n, ep);
  Grow(e, n, eq);
  for (int i = n - 1; i >= 0; --i) {
    if (e[i] != 0) return e[i] > 0 ? 1 : -1;
  }
  return 0;
}

// The differences b - a and d - c, when all four are doubles.
bool ExactDifferences(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                      double out[4]) {
  out[0] = b.x - a.x;
  out[1] = b.y - a.y;
  out[2] = d.x - c.x;
  out[3] = d.y - c.y;
  return DiffError(b.x, a.x, out[0]) == 0 && DiffError(b.y, a.y, out[1]) == 0 &&
         DiffError(d.x, c.x, out[2]) == 0 && DiffError(d.y, c.y, out[3]) == 0;
}

}  // namespace

// First with the differences as doubles when they are (neighbouring
// vertices of a ring mostly are: Sterbenz), and the products exact through
// fma; otherwise CGAL::Mpzf, which represents every double exactly and
// multiplies and adds without error.
int CrossSignExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  double v[4];
  if (ExactDifferences(a, b, c, d, v)) {
    const int s = ProductSumSign(v[0], v[3], v[1], v[2], -1.0);
    if (s != 0x7fff) return s;
  }
  const CGAL::Mpzf l = (CGAL::Mpzf(b.x) - a.x) * (CGAL::Mpzf(d.y) - c.y);
  const CGAL::Mpzf r = (CGAL::Mpzf(b.y) - a.y) * (CGAL::Mpzf(d.x) - c.x);
  return CGAL::sign(l - r);
}

int DotSignExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  double v[4];
  if (ExactDifferences(a, b, c, d, v)) {
    const int s = ProductSumSign(v[0], v[2], v[1], v[3], 1.0);
    if (s != 0x7fff) return s;
  }
  const CGAL::Mpzf l = (CGAL::Mpzf(b.x) - a.x) * (CGAL::Mpzf(d.x) - c.x);
  const CGAL::Mpzf r = (CGAL::Mpzf(b.y) - a.y) * (CGAL::Mpzf(d.y) - c.y);
  return CGAL::sign(l + r);
}

}  // namespace detail

SegmentContact ClassifySegments(const Point2& a, const Point2& b, const Point2& c,
                                const Point2& d) {
  const int o1 = Orientation(a, b, c);
  const int o2 = Orientation(a, b, d);
  const int o3 = Orientation(c, d, a);
  const int o4 = Orientation(c, d, b);
  if (o1 == 0 && o2 == 0) {
    // Collinear: compare the projections on the dominant axis.
    const bool use_x = a.x != b.x;
    auto key = [use_x](const Point2& p) { return use_x ? p.x : p.y; };
    const double lo1 = std::min(key(a), key(b)), hi1 = std::max(key(a), key(b));
    const double lo2 = std::min(key(c), key(d)), hi2 = std::max(key(c), key(d));
    const double lo = std::max(lo1, lo2), hi = std::min(hi1, hi2);
    if (lo > hi) return SegmentContact::kNone;
    return lo == hi ? SegmentContact::kTouch : SegmentContact::kOverlap;
  }
  if (o1 * o2 > 0 || o3 * o4 > 0) return SegmentContact::kNone;
  if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return SegmentContact::kCross;
  // One orientation is zero and the other pair straddles or touches: an
  // endpoint lies on the other segment.
  return SegmentContact::kTouch;
}

PointLocation LocatePoint(const Point2& p, const Ring& ring) {
  int winding = 0;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    if (a.y <= p.y) {
      if (b.y > p.y) {
        const int o = Orientation(a, b, p);
        if (o == 0) return PointLocation::kBoundary;
        if (o > 0) ++winding;
      } else if (b.y == p.y && OnSegment(p, a, b)) {
        return PointLocation::kBoundary;
      }
    } else if (b.y <= p.y) {
      const int o = Orientation(a, b, p);
      if (o == 0) return PointLocation::kBoundary;
      if (o < 0) --winding;
    }
  }
  return winding != 0 ? PointLocation::kInside : PointLocation::kOutside;
}

}  // namespace cspace::geometry
