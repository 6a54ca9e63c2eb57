#pragma once
// Exact 3D predicates on double coordinates: a floating-point filter with
// Shewchuk's orient3d error bound and an exact fallback (CGAL::Mpzf, in
// predicates_3d.cpp).

#include <cmath>

#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {
namespace detail {
int DetOfDifferencesExact(const Point3& a0, const Point3& a1, const Point3& b0, const Point3& b1,
                          const Point3& c0, const Point3& c1);
}  // namespace detail

// sign(det[a1 - a0; b1 - b0; c1 - c0]). Exact. The filter's bound is
// Shewchuk's orient3d bound A, (7 + 56u)u times the permanent of the rounded
// differences: each difference errs by one rounding, as orient3d's do.
inline int DetOfDifferences(const Point3& a0, const Point3& a1, const Point3& b0, const Point3& b1,
                            const Point3& c0, const Point3& c1) {
  const double ax = a1.x - a0.x, ay = a1.y - a0.y, az = a1.z - a0.z;
  const double bx = b1.x - b0.x, by = b1.y - b0.y, bz = b1.z - b0.z;
  const double cx = c1.x - c0.x, cy = c1.y - c0.y, cz = c1.z - c0.z;
  const double byz = by * cz - bz * cy, bzx = bz * cx - bx * cz, bxy = bx * cy - by * cx;
  const double det = ax * byz + ay * bzx + az * bxy;
  const double perm = std::fabs(ax) * (std::fabs(by * cz) + std::fabs(bz * cy)) +
                      std::fabs(ay) * (std::fabs(bz * cx) + std::fabs(bx * cz)) +
                      std::fabs(az) * (std::fabs(bx * cy) + std::fabs(by * cx));
  constexpr double kBound = (7.0 + 56.0 * 0x1p-53) * 0x1p-53;
  const double bound = kBound * perm;
  if (perm > 0x1p-900 && perm < 0x1p+1000) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return detail::DetOfDifferencesExact(a0, a1, b0, b1, c0, c1);
}

// sign(det[b - a; c - a; d - a]): +1 when d lies on the side of plane (a, b,
// c) from which a, b, c appear counter-clockwise (outside, for a face listed
// counter-clockwise seen from outside).
inline int Orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return DetOfDifferences(a, b, a, c, a, d);
}

// Whether the closed segment pq meets the closed box (lo <= hi on every
// axis). Exact: by the separating axis theorem a segment misses a box only
// along a box face normal (its coordinate range misses the box's: double
// comparisons) or along the cross product of the segment with a box edge
// (projected along that edge, all four corners of the box's rectangle lie
// strictly on one side of the segment's line: exact Orientation). O(1).
inline bool SegmentMeetsBox(const Point3& p, const Point3& q, const Box3& box) {
  const double a[3] = {p.x, p.y, p.z}, b[3] = {q.x, q.y, q.z};
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  for (int c = 0; c < 3; ++c) {
    if (std::max(a[c], b[c]) < lo[c] || std::min(a[c], b[c]) > hi[c]) return false;
  }
  for (int edge = 0; edge < 3; ++edge) {
    const int u = (edge + 1) % 3, v = (edge + 2) % 3;
    const Point2 pu{a[u], a[v]}, qu{b[u], b[v]};
    const int s00 = Orientation(pu, qu, {lo[u], lo[v]}), s01 = Orientation(pu, qu, {lo[u], hi[v]});
    const int s10 = Orientation(pu, qu, {hi[u], lo[v]}), s11 = Orientation(pu, qu, {hi[u], hi[v]});
    if (s00 == s01 && s01 == s10 && s10 == s11 && s00 != 0) return false;
  }
  return true;
}

}  // namespace cspace::geometry
