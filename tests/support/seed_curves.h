#pragma once
// Curve pairs in the form of the seed's Figs. 29-31 (Lee, Kim & Elber,
// "Polynomial/Rational Approximation of Minkowski Sum Boundary Curves",
// §5.2.3): two cubic B-splines, two quadratic B-splines, two circular arcs,
// and two ellipses (eq. 6), each about 10 units across, shared by the tests
// and cspace-bench. The seed does not print its curves' control points;
// these are ours, of the same kinds (an open convex curve against a longer
// convex one).

#include <string>
#include <vector>

#include "cspace/geometry/bspline_2d.h"

namespace cspace::testing {

struct CurvePair {
  std::string name;
  geometry::BSpline2 c1, c2;
};

std::vector<CurvePair> SeedCurvePairs();

// The ellipse (a cos t, b sin t) about `center`, counter-clockwise from
// t = 0, as a rational quadratic B-spline of four quarter arcs.
geometry::BSpline2 Ellipse(geometry::Point2 center, double a, double b);

// The distance from q to the ellipse (a cos t, b sin t) about the origin:
// the nearest of 4096 samples, then golden-section search about it (an
// oracle independent of the B-spline form). O(4096).
double EllipseDistance(geometry::Point2 q, double a, double b);

// The arc of radius r about `center` from angle a0 to a1 (a1 > a0, less
// than pi apart) as a one-segment rational quadratic B-spline.
geometry::BSpline2 Arc(geometry::Point2 center, double r, double a0, double a1);

}  // namespace cspace::testing
