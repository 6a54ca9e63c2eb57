#pragma once
// Seeded generators of test polytopes (points; the hull is taken by the caller
// through geometry::ConvexHull3 unless the polytope is built with its faces).

#include <random>
#include <utility>
#include <vector>

#include "cspace/geometry/types_3d.h"

namespace cspace::testing {

// n points uniformly on an ellipsoid with radii (rx, ry, rz), rotated by a
// uniformly random rotation and moved to center.
std::vector<geometry::Point3> EllipsoidPoints(std::mt19937_64& rng, int n, double rx, double ry,
                                              double rz, geometry::Point3 center);

// The 8 corners of an axis-aligned box.
std::vector<geometry::Point3> BoxPoints(geometry::Point3 lo, geometry::Point3 hi);

// A regular n-gon prism of circumradius r and height h about the z axis,
// rotated by the angle phase.
std::vector<geometry::Point3> PrismPoints(int n, double r, double h, double phase = 0.0);
// Two unit prisms of n sides, z and y in [-1, 1]: one along z and one along
// y. Their slope diagrams cross about n^2 / 2 times, so their sum has about
// n^2 edges from 4n points (the 3D sums' memory tests).
std::pair<std::vector<geometry::Point3>, std::vector<geometry::Point3>> CrossedPrismPoints(int n);

// Octahedron of radius r (its 6 vertices on the axes) and a regular-ish
// tetrahedron with integer corners.
std::vector<geometry::Point3> OctahedronPoints(double r);
std::vector<geometry::Point3> TetrahedronPoints();

// A cube with its faces given (6 quads, counter-clockwise seen from outside),
// or triangulated (12 triangles), from lo to hi.
geometry::Polytope3 CubeWithFaces(geometry::Point3 lo, geometry::Point3 hi, bool triangulated);

// The points rotated by a uniformly random rotation (rounded once).
std::vector<geometry::Point3> RandomlyRotated(std::mt19937_64& rng,
                                              std::vector<geometry::Point3> points);

}  // namespace cspace::testing
