#pragma once
// Internal: points whose coordinates are exact sums of two doubles, and the
// exact predicates on them. A convolution vertex a_i + b_j is held as the
// rounded sum (hi) plus its rounding error (lo), both doubles (Knuth's
// TwoSum), so the arrangement sees the exact Minkowski-sum vertex rather than
// a rounded one. For input points lo is 0 and every predicate reduces to the
// plain double one.

#include <CGAL/Mpzf.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>

#include "cspace/geometry/predicates_2d.h"
#include "expansion.h"

namespace cspace::geometry::internal {

struct SumPoint {
  double x = 0, y = 0;    // the exact value rounded to nearest
  double xl = 0, yl = 0;  // exact value minus the rounded one
  Point2 Rounded() const { return {x, y}; }
  bool HasTail() const { return xl != 0 || yl != 0; }
  friend bool operator==(const SumPoint&, const SumPoint&) = default;
};

// Adding +0.0 turns -0.0 into +0.0, so equal values have equal bits.
inline SumPoint Sum(const Point2& a, const Point2& b) {
  SumPoint p;
  detail::TwoSum(a.x, b.x, p.x, p.xl);
  detail::TwoSum(a.y, b.y, p.y, p.yl);
  p.x += 0.0;
  p.y += 0.0;
  p.xl += 0.0;
  p.yl += 0.0;
  return p;
}

inline SumPoint FromPoint(const Point2& p) { return {p.x + 0.0, p.y + 0.0, 0, 0}; }

// Exact order of two coordinates hi + lo. The rounded part decides unless
// equal: rounding to nearest is monotone and the pair is unique per value.
inline int CompareCoord(double ah, double al, double bh, double bl) {
  if (ah != bh) return ah < bh ? -1 : 1;
  return al < bl ? -1 : al > bl ? 1 : 0;
}
inline int CompareX(const SumPoint& a, const SumPoint& b) {
  return CompareCoord(a.x, a.xl, b.x, b.xl);
}
inline int CompareY(const SumPoint& a, const SumPoint& b) {
  return CompareCoord(a.y, a.yl, b.y, b.yl);
}
inline bool LexLess(const SumPoint& a, const SumPoint& b) {
  const int c = CompareX(a, b);
  return c < 0 || (c == 0 && CompareY(a, b) < 0);
}

inline CGAL::Mpzf ExactX(const SumPoint& p) { return CGAL::Mpzf(p.x) + p.xl; }
inline CGAL::Mpzf ExactY(const SumPoint& p) { return CGAL::Mpzf(p.y) + p.yl; }

// The double nearest num / den (den != 0), ties to the even one, as a
// correctly rounded division: an estimate from the operands' intervals, then
// exact comparisons with the midpoints to its two neighbours (the sign of
// 2 num - (q + q') den, with den's), moving by an ulp until both hold. NaN
// when the estimate or a neighbour is not finite (the caller rounds
// otherwise). O(1) Mpzf products; the estimate is within a few ulps, so the
// loop runs once or twice.
inline double NearestQuotient(const CGAL::Mpzf& num, const CGAL::Mpzf& den) {
  const auto [nl, nh] = num.to_interval();
  const auto [dl, dh] = den.to_interval();
  double q = (0.5 * nl + 0.5 * nh) / (0.5 * dl + 0.5 * dh);
  const int sd = CGAL::sign(den);
  const CGAL::Mpzf twice = num * 2.0;
  // sign of num / den - (a + b) / 2
  auto side = [&](double a, double b) {
    return CGAL::sign(twice - (CGAL::Mpzf(a) + b) * den) * sd;
  };
  for (int step = 0; step < 8; ++step) {
    const double up = std::nextafter(q, INFINITY), down = std::nextafter(q, -INFINITY);
    if (!std::isfinite(q) || !std::isfinite(up) || !std::isfinite(down)) return NAN;
    const int above = side(q, up);
    if (above > 0) {
      q = up;
      continue;
    }
    const int below = side(q, down);
    if (below < 0) {
      q = down;
      continue;
    }
    auto even = [](double a, double b) {
      std::uint64_t bits;
      std::memcpy(&bits, &a, sizeof bits);
      return (bits & 1) == 0 ? a : b;
    };
    if (above == 0) return even(q, up);
    if (below == 0) return even(q, down);
    return q + 0.0;
  }
  return NAN;
}

// Whether expansions take the four points exactly: every part zero or of
// magnitude in [2^-400, 2^400]. Then every value is a multiple of 2^-452,
// so no product of differences, nor any part of one, underflows, and none
// overflows.
inline bool ExpansionRange(const SumPoint& a, const SumPoint& b, const SumPoint& c,
                           const SumPoint& d) {
  for (const SumPoint* p : {&a, &b, &c, &d}) {
    for (const double v : {p->x, p->xl, p->y, p->yl}) {
      const double m = std::fabs(v);
      if (v != 0 && !(m >= 0x1p-400 && m <= 0x1p400)) return false;
    }
  }
  return true;
}

// (qh + ql) - (ph + pl) exactly, as an expansion of at most 4 parts.
inline int DifferenceExpansion(double ph, double pl, double qh, double ql, double* h) {
  const double q[2] = {ql, qh}, p[2] = {-pl, -ph};  // TwoSum pairs: increasing magnitude
  double scratch[4];
  return detail::Sum(q, 2, p, 2, h, scratch);
}

// Sign of (qh + ql) - (ph + pl), exactly. Rounding to nearest is monotonic,
// so the rounded parts, when they differ, order the exact values; equal
// ones leave the tails, whose rounded difference has the exact one's sign.
inline int DifferenceSign(double ph, double pl, double qh, double ql) {
  if (qh != ph) return qh > ph ? 1 : -1;
  return ql > pl ? 1 : (ql < pl ? -1 : 0);
}

// Sign of u1 * v2 -/+ u2 * v1 for the differences u = b - a, v = d - c
// (subtract: the cross product's form; else the dot product's), exactly.
// The two products' signs are those of their factors: only when they would
// cancel (same signs for the cross product, opposite for the dot) are the
// products formed, as expansions. Segments parallel to an axis, where the
// filter fails on every collinear or touching pair, are decided by the
// signs alone.
inline int TwoProductSign(const SumPoint& a, const SumPoint& b, const SumPoint& c,
                          const SumPoint& d, bool cross) {
  const int sux = DifferenceSign(a.x, a.xl, b.x, b.xl), suy = DifferenceSign(a.y, a.yl, b.y, b.yl);
  const int svx = DifferenceSign(c.x, c.xl, d.x, d.xl), svy = DifferenceSign(c.y, c.yl, d.y, d.yl);
  const int s = detail::SignOfSum(sux * (cross ? svy : svx), cross ? -suy * svx : suy * svy);
  if (s != 2) return s;
  double ux[4], uy[4], vx[4], vy[4];
  const int nux = DifferenceExpansion(a.x, a.xl, b.x, b.xl, ux);
  const int nuy = DifferenceExpansion(a.y, a.yl, b.y, b.yl, uy);
  const int nvx = DifferenceExpansion(c.x, c.xl, d.x, d.xl, vx);
  const int nvy = DifferenceExpansion(c.y, c.yl, d.y, d.yl, vy);
  double p1[32], p2[32], scratch[64], out[64];
  // cross: ux vy - uy vx; dot: ux vx + uy vy.
  const int n1 = detail::Product(ux, nux, cross ? vy : vx, cross ? nvy : nvx, p1, scratch);
  int n2 = detail::Product(uy, nuy, cross ? vx : vy, cross ? nvx : nvy, p2, scratch);
  if (cross) {
    for (int i = 0; i < n2; ++i) p2[i] = -p2[i];
  }
  const int n = detail::Sum(p1, n1, p2, n2, out, scratch);
  return detail::Sign(out, n);
}

// Sign of (b - a) x (d - c), exact.
inline int CrossSign(const SumPoint& a, const SumPoint& b, const SumPoint& c, const SumPoint& d) {
  if (!a.HasTail() && !b.HasTail() && !c.HasTail() && !d.HasTail()) {
    return geometry::CrossSign(a.Rounded(), b.Rounded(), c.Rounded(), d.Rounded());
  }
  // Filter on the rounded parts; the tails move each difference by at most
  // the sum of two tails.
  const double dx1 = b.x - a.x, dy1 = b.y - a.y, dx2 = d.x - c.x, dy2 = d.y - c.y;
  const double t1 = std::fabs(a.xl) + std::fabs(b.xl) + std::fabs(a.yl) + std::fabs(b.yl);
  const double t2 = std::fabs(c.xl) + std::fabs(d.xl) + std::fabs(c.yl) + std::fabs(d.yl);
  const double l = dx1 * dy2, r = dy1 * dx2, v = l - r;
  const double bound = detail::kTwoProductErrorBound * (std::fabs(l) + std::fabs(r)) +
                       1.01 * (t1 * (std::fabs(dx2) + std::fabs(dy2)) +
                               t2 * (std::fabs(dx1) + std::fabs(dy1)) + 2 * t1 * t2) +
                       detail::kUnderflowGuard;
  if (v > bound) return 1;
  if (-v > bound) return -1;
  if (ExpansionRange(a, b, c, d)) return TwoProductSign(a, b, c, d, /*cross=*/true);
  const CGAL::Mpzf ex1 = ExactX(b) - ExactX(a), ey1 = ExactY(b) - ExactY(a);
  const CGAL::Mpzf ex2 = ExactX(d) - ExactX(c), ey2 = ExactY(d) - ExactY(c);
  return CGAL::sign(ex1 * ey2 - ey1 * ex2);
}

// Sign of (b - a) . (d - c), exact.
inline int DotSign(const SumPoint& a, const SumPoint& b, const SumPoint& c, const SumPoint& d) {
  if (!a.HasTail() && !b.HasTail() && !c.HasTail() && !d.HasTail()) {
    return geometry::DotSign(a.Rounded(), b.Rounded(), c.Rounded(), d.Rounded());
  }
  if (ExpansionRange(a, b, c, d)) return TwoProductSign(a, b, c, d, /*cross=*/false);
  const CGAL::Mpzf ex1 = ExactX(b) - ExactX(a), ey1 = ExactY(b) - ExactY(a);
  const CGAL::Mpzf ex2 = ExactX(d) - ExactX(c), ey2 = ExactY(d) - ExactY(c);
  return CGAL::sign(ex1 * ex2 + ey1 * ey2);
}

inline int Orientation(const SumPoint& a, const SumPoint& b, const SumPoint& c) {
  return CrossSign(a, b, a, c);
}

inline int DirectionHalf(const SumPoint& a, const SumPoint& b) {
  const int cy = CompareY(b, a);
  return (cy > 0 || (cy == 0 && CompareX(b, a) > 0)) ? 0 : 1;
}

inline int ComparePolarAngle(const SumPoint& a0, const SumPoint& a1, const SumPoint& b0,
                             const SumPoint& b1) {
  const int ha = DirectionHalf(a0, a1), hb = DirectionHalf(b0, b1);
  if (ha != hb) return ha - hb;
  return -CrossSign(a0, a1, b0, b1);
}

inline bool InBox(const SumPoint& p, const SumPoint& a, const SumPoint& b) {
  auto between = [](int ca, int cb) { return ca * cb <= 0; };  // p between a and b
  return between(CompareX(p, a), CompareX(p, b)) && between(CompareY(p, a), CompareY(p, b));
}

inline bool OnSegment(const SumPoint& p, const SumPoint& a, const SumPoint& b) {
  return InBox(p, a, b) && Orientation(a, b, p) == 0;
}

// How the closed segments ab and cd meet; both non-degenerate. Exact.
inline SegmentContact ClassifySegments(const SumPoint& a, const SumPoint& b, const SumPoint& c,
                                       const SumPoint& d) {
  const int o1 = Orientation(a, b, c), o2 = Orientation(a, b, d);
  const int o3 = Orientation(c, d, a), o4 = Orientation(c, d, b);
  if (o1 == 0 && o2 == 0) {
    // Collinear: order the four points along the dominant axis.
    const bool use_x = CompareX(a, b) != 0;
    auto cmp = [use_x](const SumPoint& p, const SumPoint& q) {
      return use_x ? CompareX(p, q) : CompareY(p, q);
    };
    const SumPoint& lo1 = cmp(a, b) <= 0 ? a : b;
    const SumPoint& hi1 = cmp(a, b) <= 0 ? b : a;
    const SumPoint& lo2 = cmp(c, d) <= 0 ? c : d;
    const SumPoint& hi2 = cmp(c, d) <= 0 ? d : c;
    const SumPoint& lo = cmp(lo1, lo2) >= 0 ? lo1 : lo2;
    const SumPoint& hi = cmp(hi1, hi2) <= 0 ? hi1 : hi2;
    const int c_lohi = cmp(lo, hi);
    if (c_lohi > 0) return SegmentContact::kNone;
    return c_lohi == 0 ? SegmentContact::kTouch : SegmentContact::kOverlap;
  }
  if (o1 * o2 > 0 || o3 * o4 > 0) return SegmentContact::kNone;
  if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return SegmentContact::kCross;
  return SegmentContact::kTouch;
}

struct SumPointHash {
  size_t operator()(const SumPoint& p) const {
    uint64_t w[4];
    std::memcpy(&w[0], &p.x, 8);
    std::memcpy(&w[1], &p.y, 8);
    std::memcpy(&w[2], &p.xl, 8);
    std::memcpy(&w[3], &p.yl, 8);
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (uint64_t v : w) h = (h ^ v) * 0x100000001B3ull + (h >> 29);
    return static_cast<size_t>(h);
  }
};

}  // namespace cspace::geometry::internal
