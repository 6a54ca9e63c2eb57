#pragma once
// The convex hull of a point set in the plane.

#include <vector>

#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// The strictly convex hull of `points` (no collinear vertices, duplicates
// dropped), counter-clockwise from the lexicographically smallest point.
// Fewer than 3 points when all are collinear. Andrew's monotone chain over
// exact orientations (predicates_2d.h), so the hull is exact for the doubles
// given. O(n log n).
Ring ConvexHull2(std::vector<Point2> points);

}  // namespace cspace::geometry
