#pragma once
// Exact predicates on directions in R^3 (points of the unit sphere given by
// any positive multiple). A direction is a face's outward normal
// (p1 - p0) x (p2 - p0) of three of its vertices; it is never normalised.
//
// Each predicate evaluates its polynomial once in floating point on the
// rounded normals and compares it with a static bound on its absolute error,
// built from each normal's magnitude m and relative error r (see the .cpp for
// the derivation). When the sign is not certain it evaluates the same
// polynomial exactly from the input coordinates in CGAL::Mpzf (exact products
// and sums of doubles). The bounds are upper bounds, so a filtered answer is
// the exact one.

#include <array>
#include <cstddef>

#include "cspace/geometry/types_3d.h"

namespace cspace::geometry::detail {

// A face normal: 48 bytes, so the walks' working set stays in cache.
struct SphereDir {
  double v[3];        // (p1 - p0) x (p2 - p0) rounded; |v_i - exact_i| <= r * m for each i
  double m;           // an upper bound on every |exact_i|
  double r;           // relative error bound
  const Point3* src;  // p0, p1, p2: the exact source
};

// The normal of three points (src must point at p0, p1, p2 and outlive it).
SphereDir MakeSphereDir(const Point3* src);

// Counts exact evaluations; one per computation, not shared between threads.
struct PredicateCounter {
  std::size_t exact = 0;
};

// sign(det[a; b; c]) = sign(a . (b x c)): +1 when c lies left of the directed
// great circle a -> b seen from outside the sphere (a, b, c counter-clockwise).
int Orient(const SphereDir& a, const SphereDir& b, const SphereDir& c, PredicateCounter& counter);

// sign((n x a) . (n x b)): for a and b on one great circle through n, +1 when
// they lie in the same direction from n, -1 in opposite directions; 0 when a
// or b is parallel to n.
int SideAlong(const SphereDir& n, const SphereDir& a, const SphereDir& b,
              PredicateCounter& counter);

// True when a and b are the same direction (a x b = 0 and a . b > 0).
bool SameDirection(const SphereDir& a, const SphereDir& b, PredicateCounter& counter);

// An approximate dot product, for heuristics only (never for a decision).
double ApproxDot(const SphereDir& a, const SphereDir& b);

}  // namespace cspace::geometry::detail
