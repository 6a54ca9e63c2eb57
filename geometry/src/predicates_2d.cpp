#include "cspace/geometry/predicates_2d.h"

#include <CGAL/Mpzf.h>

#include "expansion.h"

namespace cspace::geometry {
namespace detail {

namespace {

// The differences b - a and d - c, when all four are doubles in the range
// where products of two are exact as expansions.
bool ExactDifferences(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                      double out[4]) {
  out[0] = b.x - a.x;
  out[1] = b.y - a.y;
  out[2] = d.x - c.x;
  out[3] = d.y - c.y;
  return ExactDifference(b.x, a.x) && ExactDifference(b.y, a.y) && ExactDifference(d.x, c.x) &&
         ExactDifference(d.y, c.y) && ExactRange(out[0], 2) && ExactRange(out[1], 2) &&
         ExactRange(out[2], 2) && ExactRange(out[3], 2);
}

int Compare(double p, double q) { return (q > p) - (q < p); }

}  // namespace

// The signs of the products first: a difference's sign is that of a
// comparison, exactly, and segments parallel to an axis (where the filter
// fails on every collinear or touching pair) need nothing more. Then
// with the differences as doubles when they are (neighbouring
// vertices of a ring mostly are: Sterbenz), the products split exactly by
// fma and summed as an expansion (expansion.h); otherwise CGAL::Mpzf, which
// represents every double exactly and multiplies and adds without error.
int CrossSignExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int s =
      SignOfSum(Compare(a.x, b.x) * Compare(c.y, d.y), -Compare(a.y, b.y) * Compare(c.x, d.x));
  if (s != 2) return s;
  double v[4], h[4];
  if (ExactDifferences(a, b, c, d, v)) return Sign(h, TwoByTwo(v[0], v[3], v[1], v[2], h));
  const CGAL::Mpzf l = (CGAL::Mpzf(b.x) - a.x) * (CGAL::Mpzf(d.y) - c.y);
  const CGAL::Mpzf r = (CGAL::Mpzf(b.y) - a.y) * (CGAL::Mpzf(d.x) - c.x);
  return CGAL::sign(l - r);
}

int DotSignExact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int s =
      SignOfSum(Compare(a.x, b.x) * Compare(c.x, d.x), Compare(a.y, b.y) * Compare(c.y, d.y));
  if (s != 2) return s;
  double v[4], h[4];
  if (ExactDifferences(a, b, c, d, v)) return Sign(h, TwoByTwo(v[0], v[2], -v[1], v[3], h));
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
