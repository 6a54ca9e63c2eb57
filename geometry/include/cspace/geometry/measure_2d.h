#pragma once
// Measures of 2D regions.

#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// Signed area of a ring, positive when counter-clockwise. O(n). Shoelace
// about the first vertex, accumulated in long double: relative error about
// n * 2^-64 times the sum of the absolute terms.
double SignedArea(const Ring& ring);

// Area of a normalized polygon with holes (outer area minus hole areas). O(n).
double Area(const PolygonWithHoles& polygon);

// Total area of a set of interior-disjoint polygons. O(n).
double Area(const PolygonSet& set);

// The smallest box holding every vertex; {0, 0, 0, 0} for an empty ring. O(n).
Box2 BoundingBox(const Ring& ring);

}  // namespace cspace::geometry
