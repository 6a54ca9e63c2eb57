#pragma once
// Seeded generators of test polygons.

#include <cstdint>
#include <random>

#include "cspace/geometry/types_2d.h"

namespace cspace::testing {

// Strictly convex counter-clockwise polygon: the exact hull of n points on an
// ellipse (radii rx, ry) rotated by a random angle about center. The hull may
// drop a few points whose rounding made them non-extreme, so the result has
// at most n vertices.
geometry::PolygonWithHoles RandomConvexPolygon(std::mt19937_64& rng, int n, double rx, double ry,
                                               geometry::Point2 center);

// Regular n-gon of circumradius r about center, first vertex at angle phase.
geometry::PolygonWithHoles RegularPolygon(int n, double r, geometry::Point2 center,
                                          double phase = 0.0);

// Axis-aligned rectangle, counter-clockwise.
geometry::PolygonWithHoles Rectangle(double x0, double y0, double x1, double y1);

// Strict convex hull (no collinear vertices), counter-clockwise, by Andrew's
// monotone chain with exact orientation.
geometry::Ring ConvexHull(std::vector<geometry::Point2> points);

}  // namespace cspace::testing
