#pragma once
// Measures of 2D regions.

#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// Signed area of a ring, positive when counter-clockwise. O(n). Shoelace
// about the first vertex, accumulated in long double: relative error about
// n * 2^-64 times the sum of the absolute terms.
double SignedArea(const Ring& ring);

// Length of a ring's boundary, its closing edge included. O(n).
double Perimeter(const Ring& ring);

// Area of a normalized polygon with holes (outer area minus hole areas). O(n).
double Area(const PolygonWithHoles& polygon);

// Total area of a set of interior-disjoint polygons. O(n).
double Area(const PolygonSet& set);

// The smallest box holding every vertex; {0, 0, 0, 0} for an empty ring. O(n).
Box2 BoundingBox(const Ring& ring);

// Whether the closed box holds p.
inline bool Contains(const Box2& b, const Point2& p) {
  return b.x0 <= p.x && p.x <= b.x1 && b.y0 <= p.y && p.y <= b.y1;
}

// The smallest box holding both.
inline Box2 Union(const Box2& a, const Box2& b) {
  return {a.x0 < b.x0 ? a.x0 : b.x0, a.y0 < b.y0 ? a.y0 : b.y0, a.x1 > b.x1 ? a.x1 : b.x1,
          a.y1 > b.y1 ? a.y1 : b.y1};
}

}  // namespace cspace::geometry
