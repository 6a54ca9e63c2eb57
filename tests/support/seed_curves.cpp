#include "seed_curves.h"

#include <cmath>
#include <numbers>

namespace cspace::testing {

using geometry::BSpline2;
using geometry::Point2;

namespace {

BSpline2 Clamped(int degree, std::vector<Point2> points) {
  BSpline2 c;
  c.degree = degree;
  c.points = std::move(points);
  const int n = static_cast<int>(c.points.size());
  const int spans = n - degree;
  for (int i = 0; i <= degree; ++i) c.knots.push_back(0);
  for (int i = 1; i < spans; ++i) c.knots.push_back(i);
  for (int i = 0; i <= degree; ++i) c.knots.push_back(spans);
  return c;
}

}  // namespace

BSpline2 Ellipse(Point2 center, double a, double b) {
  const double h = std::numbers::sqrt2 / 2;
  BSpline2 c;
  c.degree = 2;
  const double x[] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
  const double y[] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  for (int i = 0; i < 9; ++i) {
    c.points.push_back({center.x + a * x[i], center.y + b * y[i]});
    c.weights.push_back(i % 2 == 1 ? h : 1.0);
  }
  c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  return c;
}

double EllipseDistance(Point2 q, double a, double b) {
  auto d = [&](double t) { return std::hypot(q.x - a * std::cos(t), q.y - b * std::sin(t)); };
  const double step = 2 * std::numbers::pi / 4096;
  double best = 0;
  for (int k = 1; k < 4096; ++k) {
    if (d(k * step) < d(best)) best = k * step;
  }
  double lo = best - step, hi = best + step;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 80; ++i) {
    const double u = hi - g * (hi - lo), v = lo + g * (hi - lo);
    if (d(u) < d(v)) {
      hi = v;
    } else {
      lo = u;
    }
  }
  return d((lo + hi) / 2);
}

BSpline2 Arc(Point2 center, double r, double a0, double a1) {
  const geometry::Bezier2 arc = geometry::CircularArc(center, r, a0, a1);
  BSpline2 c;
  c.degree = 2;
  c.points = arc.points;
  c.weights = arc.weights;
  c.knots = {0, 0, 0, 1, 1, 1};
  return c;
}

std::vector<CurvePair> SeedCurvePairs() {
  // An open convex arch (counter-clockwise) against a longer convex curve
  // that turns through about 300 degrees.
  const std::vector<Point2> arch = {{10, 0}, {8, 3}, {5, 4}, {2, 3}, {0, 0}};
  const std::vector<Point2> blob = {{2, -1},   {2.4, 0.6},   {1.4, 1.8}, {0, 2.2},   {-1.6, 1.6},
                                    {-2.4, 0}, {-1.6, -1.7}, {0, -2.1},  {1.5, -1.6}};
  const double pi = std::numbers::pi;
  return {
      {"cubic", Clamped(3, arch), Clamped(3, blob)},
      {"quadratic", Clamped(2, arch), Clamped(2, blob)},
      {"arcs", Arc({0, 0}, 6, pi / 6, 2 * pi / 3), Arc({1, 2}, 3, pi / 6, 2 * pi / 3)},
      {"ellipses", Ellipse({0, 0}, 2, 3), Ellipse({0, 0}, 4, 2)},
  };
}

}  // namespace cspace::testing
