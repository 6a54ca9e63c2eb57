#pragma once
// Planar freeform curves: (rational) Bezier segments and clamped (rational)
// B-spline curves, the input and output form of curve convolution (Lee, Kim &
// Elber, "Polynomial/Rational Approximation of Minkowski Sum Boundary
// Curves", §3-§5). Rational curves are held as Cartesian control points with
// weights; the arithmetic runs on homogeneous points (w x, w y, w).

#include <utility>
#include <vector>

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// A Bezier segment on the parameter interval [0, 1]: degree = points - 1.
struct Bezier2 {
  std::vector<Point2> points;
  std::vector<double> weights;  // empty: polynomial; else one per point, each > 0
  int degree() const { return static_cast<int>(points.size()) - 1; }
  bool rational() const { return !weights.empty(); }
  double weight(std::size_t i) const { return weights.empty() ? 1.0 : weights[i]; }
};

// A clamped B-spline: knots.size() == points.size() + degree + 1,
// non-decreasing, the first and last knot each repeated degree + 1 times. Its
// parameter interval is [knots.front(), knots.back()].
struct BSpline2 {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Point2> points;
  std::vector<double> weights;  // empty: polynomial; else one per point, each > 0
};

// The curve checked: degree >= 1, at least degree + 1 points, the knot count,
// order and clamping above, an interval of positive length, no interior knot
// of multiplicity above degree, every number finite and within
// kMaxCoordinate, weights positive. Errors (naming input_id and the point's
// index in Location::vertex): kTooFewVertices, kNonFiniteCoordinate,
// kCoordinateTooLarge, kMalformedText (knots or weights out of form). O(n).
Result<BSpline2> ValidateBSpline(const BSpline2& curve, int input_id);

// The point at u in [0, 1] (de Casteljau on homogeneous points). O(d^2).
Point2 Evaluate(const Bezier2& curve, double u);
// The homogeneous weight w(u) at u in [0, 1] (1 for a polynomial segment). O(d^2).
double EvaluateWeight(const Bezier2& curve, double u);

// The point and its first two derivatives in u (the quotient rule on the
// homogeneous derivatives for a rational segment). O(d^2).
struct CurveJet {
  Point2 p;
  Vector2 d1, d2;
};
CurveJet EvaluateJet(const Bezier2& curve, double u);

// The segment restricted to [u0, u1] within [0, 1], reparametrized to
// [0, 1] (de Casteljau subdivision): the same trace. O(d^2).
Bezier2 SubCurve(const Bezier2& curve, double u0, double u1);

// The same trace run backwards (control points and weights reversed). O(d).
Bezier2 Reversed(Bezier2 curve);

// The same curve written with degree `degree` >= curve.degree() (degree
// elevation, repeated). O(d^2).
Bezier2 Elevated(const Bezier2& curve, int degree);

// The point of a valid B-spline at t in its interval (de Boor's algorithm).
// O(d^2 + log n).
Point2 Evaluate(const BSpline2& curve, double t);

// The B-spline's Bezier segments in parameter order, one per knot span of
// positive length (knot insertion to full multiplicity, Boehm's algorithm):
// segment i covers [k_i, k_{i+1}] of the distinct knots, mapped to [0, 1].
// Precondition: curve valid. O(n d^2).
std::vector<Bezier2> BezierSegments(const BSpline2& curve);

// Bezier segments that join end to start, all of one degree, as one clamped
// B-spline with the knots 0, 1, ..., segments.size(), each interior knot of
// multiplicity degree (C0 joints): (segments x degree) + 1 control points.
// Preconditions: at least one segment, one degree, joined ends. O(n d).
BSpline2 JoinSegments(const std::vector<Bezier2>& segments);

// The circular arc about `center` from angle a0 to a1 (radians, counter-
// clockwise when a1 > a0), 0 < |a1 - a0| < pi, as a rational quadratic
// Bezier segment (middle weight cos((a1 - a0) / 2)): its points lie on the
// circle to rounding. O(1).
Bezier2 CircularArc(Point2 center, double radius, double a0, double a1);

}  // namespace cspace::geometry
