#pragma once
// Convex polytopes: hulls, validation of given boundaries, measures and
// placement in configuration space.

#include <span>

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// The convex hull of points as a Polytope3: quickhull (Barber, Dobkin &
// Huhdanpaa 1996) with every visibility decided by the exact Orient3d, a
// point joining the hull only when some triangle sees it strictly; then
// triangles that are exactly coplanar merged into one polygonal face and
// vertices lying exactly on a hull edge removed, so the result satisfies the
// Polytope3 invariants (the same faces as CGAL's convex_hull_3 with that
// merge: tests/geometry/convex_hull_3d_cgal_test.cpp).
// Errors (Location::vertex names the point): kNonFiniteCoordinate,
// kTooFewVertices (fewer than 4 distinct points), kZeroVolume (all points
// coplanar). O(n log n) expected.
Result<Polytope3> ConvexHull3(std::span<const Point3> points);

// Checks a boundary given by the caller and returns it in normal form (the
// hull of its vertices, so coplanar triangles of a triangulated box become
// one face). Each check names the offending face (Location::ring is the face
// index, Location::vertex a vertex index):
//   kTooFewVertices  a face with fewer than 3 vertices, or an index out of range
//                    or repeated within the face;
//   kNotClosed       a directed edge with no opposite, used twice, or a surface
//                    that is not one sphere (V - E + F != 2, not connected);
//   kNonPlanarFace   a face whose vertices are not exactly coplanar;
//   kWrongOrientation a face listed clockwise seen from outside;
//   kNotConvex       a reflex edge between two faces or a reflex face corner;
//   kZeroVolume      a flat body.
// Every decision is an exact orientation predicate. O(n log n).
Result<Polytope3> ValidateConvexPolytope(const Polytope3& polytope);

// Volume by the divergence theorem over fan triangles. O(n).
double Volume(const Polytope3& polytope);

// Every vertex v becomes reference - v (exact for the origin, otherwise one
// rounding per coordinate); faces are reversed so they stay counter-clockwise
// seen from outside. The C-space obstacle of O for robot R with reference r is
// O (+) ReflectAboutReference3(R, r).
Polytope3 ReflectAboutReference3(const Polytope3& polytope, Point3 reference);

// Largest |coordinate| accepted in 3D: products of six coordinates must stay
// finite in the filters of the sphere predicates.
inline constexpr double kMaxCoordinate3 = 1e40;

}  // namespace cspace::geometry
