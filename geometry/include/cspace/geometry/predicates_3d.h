#pragma once
// Exact 3D predicates on double coordinates: a floating-point filter with
// Shewchuk's orient3d error bound and an exact fallback (CGAL::Mpzf, in
// predicates_3d.cpp).

#include <cmath>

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

}  // namespace cspace::geometry
