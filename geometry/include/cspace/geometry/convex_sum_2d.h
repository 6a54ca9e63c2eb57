#pragma once
// Minkowski sum of two convex polygons.

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// A (+) B for convex polygons, by merging the two edge sequences in order of
// polar angle (the convex case of the convolution, Lee, Kim & Elber,
// "Polynomial/Rational Approximation of Minkowski Sum Boundary Curves", §3.3.1:
// with no concave vertices every edge of one polygon pairs with exactly one
// vertex of the other).
//
// Preconditions: both polygons come from ValidatePolygon (normalized, simple).
// Convexity is checked, not assumed: a polygon with holes or a reflex vertex
// gives kNotConvex with Location::input 0 (a) or 1 (b).
//
// Returns a counter-clockwise ring with collinear vertices merged; the angle
// comparisons that decide which edges merge are exact. Each output vertex is
// a_i + b_j rounded once (to nearest), so it lies within half an ulp of the
// exact sum vertex. O(n + m).
Result<PolygonWithHoles> ConvexMinkowskiSum(const PolygonWithHoles& a, const PolygonWithHoles& b);

}  // namespace cspace::geometry
