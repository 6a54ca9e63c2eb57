#pragma once
// Seeded generators of test polygons, and a canonical order of rings.

#include <cstdint>
#include <random>
#include <vector>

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

// Star-shaped simple polygon: n vertices at evenly spaced angles, radius
// r * (1 - jitter * U[0,1)); alternate vertices pulled in by `spike` (0..1).
geometry::PolygonWithHoles RandomStar(std::mt19937_64& rng, int n, double r, double jitter,
                                      geometry::Point2 center, double spike = 0.0);

// A comb: `teeth` rectangular teeth of width w and height h on a spine.
geometry::PolygonWithHoles Comb(int teeth, double w, double h, double gap);

// A polygonal spiral band of `turns` turns and `per_turn` segments per turn.
geometry::PolygonWithHoles Spiral(double turns, int per_turn, double width);

// A rectilinear room: a rectangle with random rectangular notches cut into
// its sides (simple, axis-parallel edges).
geometry::PolygonWithHoles RectilinearRoom(std::mt19937_64& rng, int notches_per_side, double size);

// A square of side `size` with a k x k grid of square holes of side `hole`.
geometry::PolygonWithHoles SquareWithHoles(int k, double size, double hole);

// The rings of a polygon set in one order, for comparing sets vertex for
// vertex: each ring from its least vertex (LexLess), the holes sorted, the
// polygons sorted by their outer rings, outer then holes.
std::vector<geometry::Ring> CanonicalRings(const geometry::PolygonSet& set);

}  // namespace cspace::testing
