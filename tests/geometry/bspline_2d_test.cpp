// Bezier segments and B-splines (bspline_2d.h): each operation against an
// independent one (de Boor against knot insertion, de Casteljau against the
// Bernstein sum, derivatives against central differences), arcs on their
// circles, and the validation's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cspace/geometry/bspline_2d.h"
#include "seed_curves.h"

namespace cspace::geometry {
namespace {

double Dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The Bernstein sum, written out: sum_i B_i(u) w_i P_i / sum_i B_i(u) w_i.
Point2 BernsteinSum(const Bezier2& c, double u) {
  const int d = c.degree();
  double x = 0, y = 0, w = 0;
  for (int i = 0; i <= d; ++i) {
    const double b = std::tgamma(d + 1) / (std::tgamma(i + 1) * std::tgamma(d - i + 1)) *
                     std::pow(u, i) * std::pow(1 - u, d - i) * c.weight(i);
    x += b * c.points[i].x, y += b * c.points[i].y, w += b;
  }
  return {x / w, y / w};
}

TEST(Bezier2, DeCasteljauSubCurveAndElevationAgreeWithTheBernsteinSum) {
  Bezier2 c;
  c.points = {{0, 0}, {1, 3}, {4, 4}, {6, 1}, {7, -2}};
  c.weights = {1, 0.5, 2, 0.7, 1.3};
  const Bezier2 sub = SubCurve(c, 0.2, 0.7), up = Elevated(c, 7);
  EXPECT_EQ(up.degree(), 7);
  for (int k = 0; k <= 50; ++k) {
    const double u = k / 50.0;
    EXPECT_LT(Dist(Evaluate(c, u), BernsteinSum(c, u)), 1e-13);
    EXPECT_LT(Dist(Evaluate(up, u), BernsteinSum(c, u)), 1e-12);
    EXPECT_LT(Dist(Evaluate(sub, u), BernsteinSum(c, 0.2 + 0.5 * u)), 1e-12);
  }
}

TEST(Bezier2, JetMatchesCentralDifferences) {
  Bezier2 c;
  c.points = {{0, 0}, {1, 3}, {4, 4}, {6, 1}};
  c.weights = {1, 0.6, 1.8, 1};
  const double h = 1e-5;
  for (double u : {0.1, 0.35, 0.5, 0.9}) {
    const CurveJet j = EvaluateJet(c, u);
    const Point2 a = Evaluate(c, u - h), b = Evaluate(c, u + h), m = Evaluate(c, u);
    EXPECT_NEAR(j.d1.x, (b.x - a.x) / (2 * h), 1e-6);
    EXPECT_NEAR(j.d1.y, (b.y - a.y) / (2 * h), 1e-6);
    EXPECT_NEAR(j.d2.x, (b.x - 2 * m.x + a.x) / (h * h), 1e-3);
    EXPECT_NEAR(j.d2.y, (b.y - 2 * m.y + a.y) / (h * h), 1e-3);
    EXPECT_LT(Dist(j.p, m), 1e-14);
  }
}

TEST(BSpline2, BezierSegmentsTraceTheDeBoorCurveAndJoinBack) {
  for (const testing::CurvePair& pair : testing::SeedCurvePairs()) {
    for (const BSpline2& c : {pair.c1, pair.c2}) {
      ASSERT_TRUE(ValidateBSpline(c, 0).ok()) << pair.name;
      const std::vector<Bezier2> segs = BezierSegments(c);
      std::vector<double> spans;  // the distinct knots
      for (double k : c.knots) {
        if (spans.empty() || k > spans.back()) spans.push_back(k);
      }
      ASSERT_EQ(segs.size() + 1, spans.size()) << pair.name;
      for (std::size_t s = 0; s < segs.size(); ++s) {
        for (int k = 0; k <= 20; ++k) {
          const double u = k / 20.0, t = spans[s] + (spans[s + 1] - spans[s]) * u;
          EXPECT_LT(Dist(Evaluate(segs[s], u), Evaluate(c, t)), 1e-12) << pair.name;
        }
      }
      const BSpline2 joined = JoinSegments(segs);
      ASSERT_TRUE(ValidateBSpline(joined, 0).ok());
      EXPECT_EQ(joined.points.size(), segs.size() * c.degree + 1);
      for (int k = 0; k <= 100; ++k) {
        const double f = k / 100.0;
        EXPECT_LT(Dist(Evaluate(joined, f * segs.size()),
                       Evaluate(c, spans.front() + f * (spans.back() - spans.front()))),
                  1e-12)
            << pair.name;
      }
    }
  }
}

TEST(BSpline2, ArcsAndEllipsesLieOnTheirCurves) {
  const Bezier2 arc = CircularArc({1, 2}, 3, 0.3, 2.9);
  const BSpline2 ellipse = testing::Ellipse({0.5, -1}, 2, 3);
  for (int k = 0; k <= 100; ++k) {
    EXPECT_NEAR(Dist(Evaluate(arc, k / 100.0), {1, 2}), 3, 1e-14);
    const Point2 p = Evaluate(ellipse, 4 * k / 100.0);
    EXPECT_NEAR(std::pow((p.x - 0.5) / 2, 2) + std::pow((p.y + 1) / 3, 2), 1, 1e-14);
  }
}

TEST(BSpline2, ValidationNamesWhatIsWrong) {
  BSpline2 c = testing::SeedCurvePairs()[0].c1;
  BSpline2 bad = c;
  bad.knots.pop_back();
  EXPECT_EQ(ValidateBSpline(bad, 1).error().status, Status::kMalformedText);
  EXPECT_NE(ValidateBSpline(bad, 1).error().message.find("knots"), std::string::npos);
  bad = c;
  std::swap(bad.knots[4], bad.knots[5]);
  bad.knots[4] = 2;
  bad.knots[5] = 1;
  EXPECT_NE(ValidateBSpline(bad, 1).error().message.find("decreases"), std::string::npos);
  bad = c;
  bad.weights.assign(c.points.size(), 1.0);
  bad.weights[2] = 0;
  const Error e = ValidateBSpline(bad, 1).error();
  EXPECT_EQ(e.status, Status::kMalformedText);
  ASSERT_EQ(e.locations.size(), 1u);
  EXPECT_EQ(e.locations[0].input, 1);
  EXPECT_EQ(e.locations[0].vertex, 2);
  bad = c;
  bad.points[3].y = std::nan("");
  EXPECT_EQ(ValidateBSpline(bad, 0).error().status, Status::kNonFiniteCoordinate);
  bad = c;
  bad.knots[0] = -1;
  EXPECT_NE(ValidateBSpline(bad, 0).error().message.find("clamped"), std::string::npos);
  bad = c;
  bad.points.resize(3);
  bad.knots.resize(7);
  EXPECT_EQ(ValidateBSpline(bad, 0).error().status, Status::kTooFewVertices);
}

}  // namespace
}  // namespace cspace::geometry
