#pragma once
// Validation and normalization of input polygons.

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// Largest accepted |coordinate|. Keeps every predicate's products and every
// Minkowski sum vertex far from overflow.
inline constexpr double kMaxCoordinate = 1e100;

// Checks a polygon with holes and returns it normalized: consecutive duplicate
// vertices removed (also a repeated closing vertex), outer ring
// counter-clockwise, holes clockwise. Errors, each with the offending ring and
// vertex in the caller's numbering (Location::input is set to `input`):
//   kNonFiniteCoordinate, kCoordinateTooLarge  the first bad vertex;
//   kTooFewVertices   fewer than 3 distinct vertices in a ring;
//   kZeroArea         all vertices of a ring collinear;
//   kSelfIntersection two edges of one ring meet (both edges named);
//   kHoleNotInside    a hole meets the outer ring or lies outside it;
//   kHolesIntersect   two holes meet, or one lies inside another.
// Every decision uses exact predicates. O(N log N) for N vertices in all:
// the contact sweep, then one point location per hole against the outer ring
// (edges bucketed in y-slabs) and against the holes whose box holds it (grid
// buckets). A polygon without holes whose ring is strictly convex and goes
// round once (IsStrictlyConvexSimple) is simple without the sweep: O(N).
Result<PolygonWithHoles> ValidatePolygon(const PolygonWithHoles& input, int input_id = 0);

// True when the counter-clockwise simple ring turns left or goes straight at
// every vertex. O(n), exact.
bool IsConvex(const Ring& ccw_ring);

// True when the ring (no repeated consecutive vertices) turns strictly the
// same way at every vertex and its edges' directions go round exactly once:
// then it is a simple, strictly convex polygon (a locally convex closed
// polygon with turning number 1), so no sweep is needed to know it. A ring
// that turns one way but winds twice (a pentagram) is not. O(n), exact
// (orientations, and exact polar-angle comparisons to count the wraps).
bool IsStrictlyConvexSimple(const Ring& ring);

// +1 when the simple ring is counter-clockwise, -1 when clockwise: the turn at
// its lexicographically smallest vertex. O(n), exact.
int RingOrientation(const Ring& ring);

}  // namespace cspace::geometry
