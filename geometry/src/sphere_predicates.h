#pragma once
// Exact predicates on directions in R^3 (points of the unit sphere given by
// any positive multiple). A direction is a face's outward normal
// (p1 - p0) x (p2 - p0) of three of its vertices; it is never normalised.
//
// Each predicate evaluates its polynomial once in floating point together
// with a running bound on the absolute error (every + - * adds its rounding
// error and propagates the operands' bounds), and decides when |value| >
// bound. Otherwise it evaluates the same polynomial exactly from the input
// coordinates in CGAL::Mpzf (exact products and sums of doubles). The
// filter's bounds are upper bounds, so a filtered answer is the exact one.

#include <array>
#include <cstddef>

#include "cspace/geometry/types_3d.h"

namespace cspace::geometry::detail {

// A double with a bound on its absolute error.
struct Bounded {
  double v = 0.0;
  double e = 0.0;
};

struct SphereDir {
  std::array<Bounded, 3> n;  // the normal's components, each with its error bound
  Point3 p0, p1, p2;         // exact source: n = (p1 - p0) x (p2 - p0)
};

SphereDir MakeSphereDir(const Point3& p0, const Point3& p1, const Point3& p2);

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
