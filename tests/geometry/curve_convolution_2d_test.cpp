// Convolution curves and their eight approximations (curve_convolution_2d.h;
// Lee, Kim & Elber 1998, §3-§5). Oracles: the ellipse convolution in closed
// form (eq. 12), the circle of radius r1 + r2 for two arcs, and §5.2.1's
// estimates recomputed at 16 times the samples on every output segment.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cspace/geometry/curve_convolution_2d.h"
#include "cspace/geometry/offset_pieces_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "seed_curves.h"

namespace cspace::geometry {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

double Dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
double Cross(Vector2 a, Vector2 b) { return a.x * b.y - a.y * b.x; }

std::vector<CompatiblePair> Pairs(const testing::CurvePair& c) {
  Result<std::vector<CompatiblePair>> r = CompatibleSubdivision(c.c1, c.c2);
  EXPECT_TRUE(r.ok()) << c.name << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : std::vector<CompatiblePair>{};
}

const testing::CurvePair& Named(const std::string& name) {
  static const std::vector<testing::CurvePair> pairs = testing::SeedCurvePairs();
  for (const testing::CurvePair& p : pairs) {
    if (p.name == name) return p;
  }
  std::abort();
}

// Eq. 12: the convolution of (a cos t, b sin t) and (p cos s, q sin s).
Point2 EllipseConvolution(double a, double b, double p, double q, double t) {
  const double k = a * q / (b * p);
  const double r = std::sqrt(k * k * std::sin(t) * std::sin(t) + std::cos(t) * std::cos(t));
  return {a * std::cos(t) + p * std::cos(t) / r, b * std::sin(t) + q * k * std::sin(t) / r};
}

TEST(CompatibleSubdivision, EllipseConvolutionPointsAreEquation12s) {
  // (2 cos t, 3 sin t) and (4 cos s, 2 sin s): the seed's Fig. 7.
  const std::vector<CompatiblePair> pairs = Pairs(Named("ellipses"));
  ASSERT_GE(pairs.size(), 4u);
  double turned = 0;
  for (const CompatiblePair& pr : pairs) {
    for (int k = 0; k <= 50; ++k) {
      const double u = k / 50.0;
      const Point2 c1 = Evaluate(pr.c1, u);
      const double t = std::atan2(c1.y / 3, c1.x / 2);
      EXPECT_LT(Dist(ConvolutionPoint(pr, u), EllipseConvolution(2, 3, 4, 2, t)), 1e-12);
    }
    const Vector2 a = EvaluateJet(pr.c1, 0).d1, b = EvaluateJet(pr.c1, 1).d1;
    turned += std::atan2(Cross(a, b), a.x * b.x + a.y * b.y);
  }
  EXPECT_NEAR(turned, 2 * std::numbers::pi, 1e-9);  // the whole Gauss map, once
}

TEST(CompatibleSubdivision, PairsMatchTangentsAtTheirEndsAndCutAtInflections) {
  // An S curve: one inflection, so its pieces have curvature of one sign.
  BSpline2 s;
  s.degree = 3;
  s.points = {{0, 0}, {3, 4}, {6, -4}, {9, 0}};
  s.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  const BSpline2 blob = Named("cubic").c2;
  const std::vector<CompatiblePair> pairs = Pairs({"s", s, blob});
  ASSERT_FALSE(pairs.empty());
  int negative = 0, positive = 0;
  for (const CompatiblePair& pr : pairs) {
    for (double u : {0.0, 1.0}) {
      const Vector2 a = EvaluateJet(pr.c1, u).d1;
      const Vector2 b = EvaluateJet(pr.c2, MatchingParameter(pr, u)).d1;
      EXPECT_LT(std::fabs(Cross(a, b)) / (std::hypot(a.x, a.y) * std::hypot(b.x, b.y)), 1e-9);
      EXPECT_NEAR(MatchingParameter(pr, u), u, 1e-9);
    }
    double sign = 0;
    for (int k = 0; k <= 256; ++k) {
      const CurveJet j = EvaluateJet(pr.c1, k / 256.0);
      const double kappa = Cross(j.d1, j.d2);
      if (sign == 0) sign = kappa;
      EXPECT_GE(kappa * sign, 0) << "curvature changes sign inside a piece";
    }
    ++(sign > 0 ? positive : negative);
  }
  // The clockwise half is reversed, so both halves appear turning counter-
  // clockwise; both halves of the S are matched against the blob.
  EXPECT_GT(pairs.size(), 1u);
  EXPECT_EQ(negative, 0);
}

// Every segment: within the tolerance by its estimate at 16 x the samples
// (64 samples of a smooth deviation miss less than 1 % of its peak), and
// ending at convolution points of its source, which chain.
void ExpectWithinTolerance(const CurveConvolution& r, const CurveConvolutionOptions& o,
                           const std::string& what) {
  ASSERT_EQ(r.segment_curves.size(), r.sources.size());
  ASSERT_EQ(r.segments, r.sources.size());
  EXPECT_LE(r.error, o.tolerance) << what;
  for (std::size_t i = 0; i < r.sources.size(); ++i) {
    const CompatiblePair& src = r.sources[i];
    const Bezier2& seg = r.segment_curves[i];
    const double dense = o.measure == CurveErrorMeasure::kDistance
                             ? DistanceDeviation(src, seg, 1024)
                             : NormalDeviation(src, seg, 1024);
    EXPECT_LE(dense, 1.01 * o.tolerance) << what << " segment " << i;
    const Point2 c0 = Evaluate(src.c1, 0), c1 = Evaluate(src.c1, 1);
    const Point2 d0 = Evaluate(src.c2, 0), d1 = Evaluate(src.c2, 1);
    EXPECT_LT(Dist(seg.points.front(), {c0.x + d0.x, c0.y + d0.y}), 1e-9) << what;
    EXPECT_LT(Dist(seg.points.back(), {c1.x + d1.x, c1.y + d1.y}), 1e-9) << what;
  }
}

TEST(CurveConvolution, EveryMethodMeetsItsToleranceOnEveryPair) {
  for (const testing::CurvePair& cp : testing::SeedCurvePairs()) {
    const std::vector<CompatiblePair> pairs = Pairs(cp);
    for (CurveErrorMeasure measure :
         {CurveErrorMeasure::kDistance, CurveErrorMeasure::kNormalDeviation}) {
      for (CurveMethod m : kCurveMethods) {
        if (!MeasureApplies(m, measure)) continue;
        std::size_t coarse = 0;
        for (double tol : measure == CurveErrorMeasure::kDistance
                              ? std::vector<double>{1e-1, 1e-3}
                              : std::vector<double>{5 * kDeg, 1 * kDeg}) {
          CurveConvolutionOptions o;
          o.method = m, o.measure = measure, o.tolerance = tol;
          const std::string what = cp.name + " " + CurveMethodName(m) + " " + std::to_string(tol);
          Result<CurveConvolution> r = ApproximateConvolution(pairs, o);
          ASSERT_TRUE(r.ok()) << what << ": " << r.error().message;
          ExpectWithinTolerance(r.value(), o, what);
          EXPECT_GE(r.value().control_points, coarse) << what;  // finer never needs fewer
          coarse = r.value().control_points;
        }
      }
    }
  }
}

TEST(CurveConvolution, ReparametrizationIsExactOnTwoArcsOfOneAngle) {
  // §5.2.3 on Fig. 31: LRC, TMC and SRC give the exact convolution of two
  // arcs, the arc of radius 6 + 3 about the centres' sum, in 3 control points.
  const std::vector<CompatiblePair> pairs = Pairs(Named("arcs"));
  ASSERT_EQ(pairs.size(), 1u);
  for (CurveMethod m : {CurveMethod::kLrc, CurveMethod::kTmc, CurveMethod::kSrc}) {
    CurveConvolutionOptions o;
    o.method = m, o.measure = CurveErrorMeasure::kNormalDeviation, o.tolerance = 0.5 * kDeg;
    const Result<CurveConvolution> r = ApproximateConvolution(pairs, o);
    ASSERT_TRUE(r.ok()) << CurveMethodName(m);
    EXPECT_EQ(r.value().control_points, 3u) << CurveMethodName(m);
    const BSpline2& c = r.value().curves.at(0);
    EXPECT_EQ(c.degree, 2);
    for (int k = 0; k <= 100; ++k) {
      EXPECT_NEAR(Dist(Evaluate(c, c.knots.back() * k / 100.0), {1, 2}), 9, 1e-12);
    }
  }
}

TEST(CurveConvolution, DegreesAreTable1s) {
  struct Expect {
    const char* curves;
    CurveMethod method;
    int degree;
  };
  // d1 = 3 (cubic), d1 = 2 rational (arcs).
  const Expect cases[] = {
      {"cubic", CurveMethod::kCtc, 3}, {"cubic", CurveMethod::kLsc, 3},
      {"cubic", CurveMethod::kHic, 3}, {"cubic", CurveMethod::kQac, 7},
      {"cubic", CurveMethod::kLrc, 3}, {"arcs", CurveMethod::kQac, 6},
      {"arcs", CurveMethod::kCtc, 2},  {"quadratic", CurveMethod::kQac, 4},
  };
  for (const Expect& e : cases) {
    CurveConvolutionOptions o;
    o.method = e.method;
    o.measure = e.method == CurveMethod::kLrc ? CurveErrorMeasure::kNormalDeviation
                                              : CurveErrorMeasure::kDistance;
    o.tolerance = o.measure == CurveErrorMeasure::kDistance ? 1e-2 : 1 * kDeg;
    const Result<CurveConvolution> r = ApproximateConvolution(Pairs(Named(e.curves)), o);
    ASSERT_TRUE(r.ok());
    for (const BSpline2& c : r.value().curves) {
      EXPECT_EQ(c.degree, e.degree) << e.curves << " " << CurveMethodName(e.method);
    }
  }
}

TEST(CurveConvolution, QuadraticApproximationKeepsTheExactNormal) {
  // §5.2.1: QAC's C~2'(t) = Q2'(s(t)) is parallel to C1'(t) by eq. 36, so
  // its normal deviation vanishes whatever its distance error: a check of
  // the symbolic composition C1 + Q2(N / D).
  for (const char* name : {"cubic", "ellipses", "arcs"}) {
    CurveConvolutionOptions o;
    o.method = CurveMethod::kQac, o.tolerance = 1e-2;
    const Result<CurveConvolution> r = ApproximateConvolution(Pairs(Named(name)), o);
    ASSERT_TRUE(r.ok());
    for (std::size_t i = 0; i < r.value().sources.size(); ++i) {
      EXPECT_LT(NormalDeviation(r.value().sources[i], r.value().segment_curves[i], 256), 1e-7)
          << name;
    }
  }
}

TEST(CurveConvolution, RefusesWhatItCannotDo) {
  const std::vector<CompatiblePair> pairs = Pairs(Named("cubic"));
  CurveConvolutionOptions o;
  o.method = CurveMethod::kQac, o.measure = CurveErrorMeasure::kNormalDeviation;
  EXPECT_EQ(ApproximateConvolution(pairs, o).error().status, Status::kMalformedText);
  o.method = CurveMethod::kSrc, o.measure = CurveErrorMeasure::kDistance;
  EXPECT_EQ(ApproximateConvolution(pairs, o).error().status, Status::kMalformedText);
  o.method = CurveMethod::kLsc, o.tolerance = 0;
  EXPECT_EQ(ApproximateConvolution(pairs, o).error().status, Status::kMalformedText);
  o.tolerance = 1e-9, o.max_segments = 8;
  const Error e = ApproximateConvolution(pairs, o).error();
  EXPECT_EQ(e.status, Status::kLimitExceeded);
  EXPECT_EQ(e.limit, Limit::kConvolutionSegments);
  CurveMethod parsed{};
  EXPECT_TRUE(ParseCurveMethod("tmc", &parsed));
  EXPECT_EQ(parsed, CurveMethod::kTmc);
  EXPECT_FALSE(ParseCurveMethod("xyz", &parsed));
  BSpline2 cusp;  // a derivative that vanishes at u = 1/2
  cusp.degree = 2;
  cusp.points = {{0, 0}, {1, 1}, {0, 0}};
  cusp.knots = {0, 0, 0, 1, 1, 1};
  EXPECT_EQ(CompatibleSubdivision(cusp, Named("cubic").c2).error().status, Status::kMalformedText);
}

}  // namespace
}  // namespace cspace::geometry

namespace cspace::geometry {
namespace {

// Hostile curves: random control points (loops, cusps, inflections, near-
// straight pieces, huge and tiny scales). Every call answers, ok or an
// error, within its budget: no crash, no unbounded subdivision.
TEST(CurveConvolution, RandomCurvesAnswerWithinTheBudget) {
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> coord(-1, 1);
  std::uniform_int_distribution<int> pick(0, 7);
  int answered_ok = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double scale = std::pow(10.0, std::uniform_int_distribution<int>(-6, 6)(rng));
    BSpline2 c[2];
    for (BSpline2& b : c) {
      b.degree = 2 + trial % 2;
      const int n = b.degree + 1 + pick(rng) % 4;
      for (int i = 0; i < n; ++i) b.points.push_back({scale * coord(rng), scale * coord(rng)});
      if (trial % 3 == 0) {
        for (int i = 0; i < n; ++i) b.weights.push_back(0.2 + std::fabs(coord(rng)));
      }
      if (trial % 7 == 0) b.points[1] = b.points[0];  // a vanishing derivative at the start
      for (int i = 0; i <= b.degree; ++i) b.knots.push_back(0);
      for (int i = 1; i < n - b.degree; ++i) b.knots.push_back(i);
      for (int i = 0; i <= b.degree; ++i) b.knots.push_back(n - b.degree);
    }
    const Result<std::vector<CompatiblePair>> pairs = CompatibleSubdivision(c[0], c[1]);
    if (!pairs.ok()) continue;
    const CurveMethod m = kCurveMethods[pick(rng)];
    CurveConvolutionOptions o;
    o.method = m;
    o.measure = MeasureApplies(m, CurveErrorMeasure::kDistance)
                    ? CurveErrorMeasure::kDistance
                    : CurveErrorMeasure::kNormalDeviation;
    o.tolerance = o.measure == CurveErrorMeasure::kDistance ? 1e-3 * scale : 2 * kDeg;
    o.max_segments = 400;
    const Result<CurveConvolution> r = ApproximateConvolution(pairs.value(), o);
    if (r.ok()) {
      ++answered_ok;
      EXPECT_LE(r.value().segments, o.max_segments);
      EXPECT_LE(r.value().error, o.tolerance) << "trial " << trial;
    } else {
      EXPECT_TRUE(r.error().status == Status::kLimitExceeded ||
                  r.error().status == Status::kPrecisionExceeded)
          << "trial " << trial << ": " << r.error().message;
    }
  }
  EXPECT_GT(answered_ok, 20);
}

// A shape's boundary as pieces: the capsule's two sides and half circles
// bound its area 2 r len + pi r^2, joined as ValidateCurvedPolygon wants.
TEST(ShapeBoundary, ACapsuleIsTwoLinesAndTwoHalfCircles) {
  const CurvedPolygon2 capsule = ShapeBoundary(MakeCapsule({1, 2}, {4, 6}, 0.5));
  ASSERT_EQ(capsule.outer.size(), 4u);
  EXPECT_EQ(capsule.outer[1].kind, CurvePiece::Kind::kArc);
  EXPECT_NEAR(CurvedRingArea(capsule.outer), 2 * 0.5 * 5 + std::numbers::pi * 0.25, 1e-12);
  EXPECT_TRUE(ValidateCurvedPolygon(capsule, 0).ok());
  const CurvedPolygon2 disk = ShapeBoundary(MakeDisk({1, 2}, 3));
  ASSERT_EQ(disk.outer.size(), 1u);
  EXPECT_NEAR(CurvedRingArea(disk.outer), std::numbers::pi * 9, 1e-12);
  const CurvedPolygon2 square =
      ShapeBoundary(MakeRoundedPolygon({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}}, 0));
  ASSERT_EQ(square.outer.size(), 4u);
  EXPECT_NEAR(CurvedRingArea(square.outer), 1, 1e-15);
}

CurvedPolygon2 OneCurve(const BSpline2& c) { return {{SplinePiece(c)}, {}}; }

// An ellipse's boundary (one rational B-spline) against a disk's circle: the
// ellipse's offset curve, as one closed curve, every point of it (1024 a
// segment) at the disk's radius from the ellipse to within the tolerance,
// for a method with the distance estimate and one exact on the circle.
TEST(BoundaryConvolution, AnEllipseAndADiskGiveTheEllipsesOffset) {
  const CurvedPolygon2 ellipse = OneCurve(testing::Ellipse({0, 0}, 2, 3));
  const CurvedPolygon2 disk = ShapeBoundary(MakeDisk({1, -1}, 0.5));
  for (CurveMethod m : {CurveMethod::kLsc, CurveMethod::kTmc}) {
    CurveConvolutionOptions o;
    o.method = m;
    o.measure =
        m == CurveMethod::kLsc ? CurveErrorMeasure::kDistance : CurveErrorMeasure::kNormalDeviation;
    o.tolerance = m == CurveMethod::kLsc ? 1e-4 : 1 * kDeg;
    const Result<CurveConvolution> r = ApproximateBoundaryConvolution(ellipse, disk, o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const CurveConvolution& c = r.value();
    ASSERT_EQ(c.curves.size(), 1u) << CurveMethodName(m);
    EXPECT_LT(Dist(c.curves[0].points.front(), c.curves[0].points.back()), 1e-9);
    // LSC's points lie within its distance of the circle about C1's points.
    // TMC's are C1(t) + C2(s(t)), on that circle but where its normal turns
    // by phi <= the tolerance from the ellipse's: between the ellipse's
    // tangent line at C1(t) (the ellipse is convex) at r cos phi and r.
    const double within =
        m == CurveMethod::kLsc ? 1.01 * o.tolerance : 1.01 * 0.5 * (1 - std::cos(o.tolerance));
    double worst = 0;
    for (const Bezier2& seg : c.segment_curves) {
      for (int k = 0; k <= 64; ++k) {
        const Point2 q = Evaluate(seg, k / 64.0);
        worst =
            std::max(worst, std::fabs(testing::EllipseDistance({q.x - 1, q.y + 1}, 2, 3) - 0.5));
      }
    }
    EXPECT_LE(worst, within) << CurveMethodName(m);
  }
}

// One curve each: the same answer as the pair form.
TEST(BoundaryConvolution, OneCurveEachIsThePairForm) {
  for (const testing::CurvePair& cp : testing::SeedCurvePairs()) {
    CurveConvolutionOptions o;
    o.tolerance = 1e-3;
    const Result<CurveConvolution> rings =
        ApproximateBoundaryConvolution(OneCurve(cp.c1), OneCurve(cp.c2), o);
    const Result<CurveConvolution> pairs = ApproximateConvolution(Pairs(cp), o);
    ASSERT_TRUE(rings.ok() && pairs.ok()) << cp.name;
    EXPECT_EQ(rings.value().segments, pairs.value().segments) << cp.name;
    EXPECT_EQ(rings.value().control_points, pairs.value().control_points) << cp.name;
    EXPECT_EQ(rings.value().error, pairs.value().error) << cp.name;
  }
}

// Lines match single points: a polygon's boundary with a circle has no
// curved convolution (its arcs are exact copies), and a capsule's half
// circles against a disk give two arcs of the summed radius.
TEST(BoundaryConvolution, LinesAndCornersAreLeftOut) {
  CurveConvolutionOptions o;
  o.method = CurveMethod::kLrc;
  o.measure = CurveErrorMeasure::kNormalDeviation;
  o.tolerance = 1e-3;
  const CurvedPolygon2 disk = ShapeBoundary(MakeDisk({0, 0}, 1));
  const CurvedPolygon2 square =
      ShapeBoundary(MakeRoundedPolygon({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}}, 0));
  const Result<CurveConvolution> none = ApproximateBoundaryConvolution(square, disk, o);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none.value().segments, 0u);
  EXPECT_TRUE(none.value().curves.empty());
  const CurvedPolygon2 capsule = ShapeBoundary(MakeCapsule({0, 0}, {4, 0}, 0.5));
  const Result<CurveConvolution> two = ApproximateBoundaryConvolution(capsule, disk, o);
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(two.value().curves.size(), 2u);
  for (std::size_t i = 0; i < two.value().segment_curves.size(); ++i) {
    const Bezier2& seg = two.value().segment_curves[i];
    const Point2 end = seg.points.front();  // about (0, 0) or (4, 0)
    const Point2 centre{end.x > 2 ? 4.0 : 0.0, 0};
    for (int k = 0; k <= 32; ++k) EXPECT_NEAR(Dist(Evaluate(seg, k / 32.0), centre), 1.5, 1e-12);
  }
}

TEST(BoundaryConvolution, BudgetsAndDeadlines) {
  const CurvedPolygon2 ellipse = OneCurve(testing::Ellipse({0, 0}, 2, 3));
  const CurvedPolygon2 disk = ShapeBoundary(MakeDisk({0, 0}, 1));
  CurveConvolutionOptions o;
  o.max_segments = 15;  // 4 ellipse segments x 4 quarter circles = 16 pairs
  const Result<CurveConvolution> many = ApproximateBoundaryConvolution(ellipse, disk, o);
  ASSERT_FALSE(many.ok());
  EXPECT_EQ(many.error().status, Status::kLimitExceeded);
  EXPECT_EQ(many.error().limit, Limit::kConvolutionSegments);
  o.max_segments = 1 << 16;
  o.deadline = Deadline(Deadline::Clock::now() - std::chrono::seconds(1));
  const Result<CurveConvolution> late = ApproximateBoundaryConvolution(ellipse, disk, o);
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().status, Status::kCancelled);
}

}  // namespace
}  // namespace cspace::geometry
