// Regions bounded by lines, arcs and B-splines (curved_polygon_2d.h) and
// their conservative polygons: analytic areas of a disk, a square with a
// round hole and a rounded curved shape; points of the exact boundary inside
// (up to the stated rounding margin); every vertex within the bound of the
// exact boundary; errors that name the piece.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "seed_curves.h"

namespace cspace::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

double Dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Distance from p to the ring's polyline.
double DistToRing(Point2 p, const Ring& r) {
  double best = INFINITY;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point2 a = r[i], b = r[(i + 1) % r.size()];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t =
        std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

// Inside the polygon with holes, or within `margin` of its boundary.
bool Covered(Point2 p, const PolygonWithHoles& poly, double margin) {
  bool inside = LocatePoint(p, poly.outer) != PointLocation::kOutside;
  for (const Ring& h : poly.holes) inside = inside && LocatePoint(p, h) != PointLocation::kInside;
  if (inside) return true;
  double d = DistToRing(p, poly.outer);
  for (const Ring& h : poly.holes) d = std::min(d, DistToRing(p, h));
  return d <= margin;
}

CurvedPolygon2 Disk(Point2 c, double r) { return {{ArcPiece(c, r, 0.3, 2 * kPi)}, {}}; }

// A closed cubic B-spline blob (first and last control points equal).
CurvedPolygon2 Blob() {
  BSpline2 s;
  s.degree = 3;
  s.points = {{4, 0}, {4, 3}, {1, 4}, {-3, 3}, {-4, -1}, {-1, -4}, {3, -3}, {4, 0}};
  s.knots = {0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5};
  return {{SplinePiece(s)}, {}};
}

TEST(CurvedPolygon, DiskAreaAndVerticesAreWithinTheBound) {
  for (double tol : {1e-1, 1e-3, 1e-6}) {
    auto r = ConservativeCurvedPolygon(Disk({1, 2}, 3), tol, 0, 1 << 20, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const ConservativeCurved& c = r.value();
    EXPECT_LE(c.bound, tol);
    EXPECT_GT(c.margin, 0);
    EXPECT_LT(c.margin, 1e-12);
    const double area = Area(c.polygon);
    EXPECT_GE(area, kPi * 9 * (1 - 1e-14)) << tol;
    EXPECT_LE(area, kPi * std::pow(3 + c.bound, 2)) << tol;
    for (const Point2& v : c.polygon.outer) {
      EXPECT_GE(Dist(v, {1, 2}), 3 - c.margin);
      EXPECT_LE(Dist(v, {1, 2}), 3 + c.bound + c.margin);
    }
    // Within 4x the fewest sides of a circumscribed polygon at this bound
    // (pi / acos(r / (r + tol))): the chord bound is twice that polygon's
    // error (sqrt 2 more pieces), halving overshoots by up to 2, and a few
    // tangent points stay where rounding puts them outside their line; the
    // tangent points of the walk are otherwise dropped (without that, 6x).
    EXPECT_LE(static_cast<double>(c.polygon.outer.size()), 4 * kPi / std::acos(3 / (3 + tol)))
        << tol;
    for (int k = 0; k < 2000; ++k) {
      const double a = 2 * kPi * k / 2000;
      EXPECT_TRUE(Covered({1 + 3 * std::cos(a), 2 + 3 * std::sin(a)}, c.polygon, c.margin));
    }
  }
}

TEST(CurvedPolygon, ARoundHoleShrinksTheHoleNotTheSolid) {
  const CurvedRing square = {LinePiece({0, 0}, {10, 0}), LinePiece({10, 0}, {10, 10}),
                             LinePiece({10, 10}, {0, 10}), LinePiece({0, 10}, {0, 0})};
  for (double sweep : {-2 * kPi, 2 * kPi}) {  // either orientation of the hole
    const CurvedPolygon2 shape{square, {{ArcPiece({5, 5}, 2, 0, sweep)}}};
    auto r = ConservativeCurvedPolygon(shape, 1e-4, 0, 1 << 20, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const PolygonWithHoles& p = r.value().polygon;
    ASSERT_EQ(p.holes.size(), 1u);
    EXPECT_GE(Area(p), 100 - 4 * kPi);
    EXPECT_LE(Area(p), 100 - kPi * std::pow(2 - r.value().bound, 2));
    for (const Point2& v : p.holes[0]) EXPECT_LE(Dist(v, {5, 5}), 2 + r.value().margin);
  }
}

TEST(CurvedPolygon, BlobPointsAreCoveredAndVerticesNearTheCurve) {
  const CurvedPolygon2 blob = Blob();
  for (double tol : {1e-2, 1e-5}) {
    auto r = ConservativeCurvedPolygon(blob, tol, 0, 1 << 20, 0);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const ConservativeCurved& c = r.value();
    std::vector<Point2> curve;
    for (int k = 0; k <= 20000; ++k)
      curve.push_back(Evaluate(blob.outer[0].spline, 5.0 * k / 20000));
    for (const Point2& p : curve) EXPECT_TRUE(Covered(p, c.polygon, c.margin)) << tol;
    // Each vertex within the bound of the curve (sampled densely enough that
    // the samples' spacing, under 3e-3, adds at most its square's worth).
    for (const Point2& v : c.polygon.outer) {
      double d = INFINITY;
      for (const Point2& p : curve) d = std::min(d, Dist(v, p));
      EXPECT_LE(d, c.bound + 2e-3) << tol;
    }
    EXPECT_EQ(c.piece_of_vertex.size(), 1u);
  }
}

TEST(CurvedPolygon, RoundedCurvedShapeIsConservativeWithinTheTolerance) {
  // A disk ring grown by 0.5: the disk of radius 3.5.
  const RoundedShape2 shape = MakeCurvedShape(Disk({0, 0}, 3), 0.5);
  auto r = ConservativePolygon(shape, 1e-4, 0, {}, 0);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_LE(r.value().bound, 1e-4);
  EXPECT_GE(Area(r.value().polygon), kPi * 3.5 * 3.5);
  EXPECT_LE(Area(r.value().polygon), kPi * std::pow(3.5 + r.value().bound, 2));
  // As an obstacle of a disk robot of radius 1: the C-obstacle holds the
  // disk of radius 4.5 about the reference's offset.
  auto cs = BuildCurvedCspace2({shape}, MakeDisk({0, 0}, 1), {0, 0}, 1e-4);
  ASSERT_TRUE(cs.ok()) << cs.error().message;
  EXPECT_TRUE(cs.value().curved);
  EXPECT_LE(cs.value().curve_bound, 1e-4);
  EXPECT_GE(Area(cs.value().obstacles), kPi * 4.5 * 4.5);
  EXPECT_LE(Area(cs.value().obstacles), kPi * std::pow(4.5 + 1e-4, 2));
  // And as a robot among a square obstacle (polygon and sum path).
  const PolygonWithHoles square{{{10, 0}, {12, 0}, {12, 2}, {10, 2}}, {}};
  auto cs2 = BuildCurvedCspace2({MakeRoundedPolygon(square, 0)},
                                MakeCurvedShape(Disk({0, 0}, 1), 0), {0, 0}, 1e-4);
  ASSERT_TRUE(cs2.ok()) << cs2.error().message;
  EXPECT_GE(Area(cs2.value().obstacles), 4 + 8 + kPi);
  EXPECT_LE(Area(cs2.value().obstacles), 4 + 8 * (1 + 1e-4) + kPi * std::pow(1 + 1e-4, 2));
}

TEST(CurvedPolygon, ErrorsNameThePiece) {
  const CurvedRing open = {LinePiece({0, 0}, {10, 0}), LinePiece({10, 0}, {10, 10}),
                           LinePiece({10, 10.5}, {0, 0})};
  auto gap = ValidateCurvedPolygon({open, {}}, 2);
  ASSERT_FALSE(gap.ok());
  EXPECT_EQ(gap.error().status, Status::kMalformedText);
  ASSERT_EQ(gap.error().locations.size(), 1u);
  EXPECT_EQ(gap.error().locations[0].input, 2);
  EXPECT_EQ(gap.error().locations[0].vertex, 2);
  EXPECT_NE(gap.error().message.find("must join"), std::string::npos);

  CurvedPolygon2 bad = Blob();
  bad.outer[0].spline.weights.assign(8, 1.0);
  bad.outer[0].spline.weights[3] = -1;
  auto w = ValidateCurvedPolygon(bad, 0);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().locations[0].vertex, 0);
  EXPECT_NE(w.error().message.find("piece 0: control point 3"), std::string::npos)
      << w.error().message;

  auto arc = ValidateCurvedPolygon({{ArcPiece({0, 0}, 0, 0, kPi)}, {}}, 0);
  EXPECT_EQ(arc.error().status, Status::kZeroArea);

  // A figure eight: the polygon of its pieces crosses itself; the error
  // names a piece, not a vertex of the polygon.
  BSpline2 eight;
  eight.degree = 3;
  eight.points = {{0, 0}, {4, 4}, {4, -4}, {-4, 4}, {-4, -4}, {0, 0}};
  eight.knots = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
  const CurvedPolygon2 e{{SplinePiece(eight)}, {}};
  ASSERT_TRUE(ValidateCurvedPolygon(e, 0).ok());
  auto crossed = ConservativeCurvedPolygon(e, 1e-3, 0, 1 << 20, 0);
  ASSERT_FALSE(crossed.ok());
  EXPECT_EQ(crossed.error().status, Status::kSelfIntersection);
  EXPECT_NE(crossed.error().message.find("pieces' polygon"), std::string::npos);
  for (const Location& at : crossed.error().locations) EXPECT_LE(at.vertex, 0);

  auto many = ConservativeCurvedPolygon(Disk({0, 0}, 1), 1e-12, 0, 100, 0);
  EXPECT_EQ(many.error().status, Status::kLimitExceeded);
}

}  // namespace
}  // namespace cspace::geometry

namespace cspace::geometry {
namespace {

// Eq. 12 of Lee, Kim & Elber: the boundary of (a cos t, b sin t) (+)
// (p cos s, q sin s), both centred at the origin.
Point2 Eq12(double a, double b, double p, double q, double t) {
  const double k = a * q / (b * p);
  const double r = std::sqrt(k * k * std::sin(t) * std::sin(t) + std::cos(t) * std::cos(t));
  return {a * std::cos(t) + p * std::cos(t) / r, b * std::sin(t) + q * k * std::sin(t) / r};
}

TEST(CurvedPolygon, EllipsePlusEllipseHoldsEquation12sCurve) {
  // Two ellipses as rings of rational quadratic B-splines; the robot is
  // centrally symmetric, so the C-obstacle is the sum, bounded by eq. 12.
  const RoundedShape2 o = MakeCurvedShape({{SplinePiece(testing::Ellipse({0, 0}, 2, 3))}, {}}, 0);
  const RoundedShape2 r = MakeCurvedShape({{SplinePiece(testing::Ellipse({0, 0}, 4, 2))}, {}}, 0);
  for (double tol : {1e-2, 1e-5}) {
    auto cs = BuildCurvedCspace2({o}, r, {0, 0}, tol);
    ASSERT_TRUE(cs.ok()) << cs.error().message;
    const double bound = cs.value().curve_bound;
    EXPECT_LE(bound, tol);
    ASSERT_EQ(cs.value().obstacles.size(), 1u);
    const PolygonWithHoles& c = cs.value().obstacles[0];
    Ring exact;
    for (int k = 0; k < 20000; ++k) exact.push_back(Eq12(2, 3, 4, 2, 2 * kPi * k / 20000));
    // Never under: every point of eq. 12 (within an ulp or two of the curve;
    // the polygon keeps its rounding margin, some 1e-13, beyond it).
    for (const Point2& p : exact) ASSERT_NE(LocatePoint(p, c.outer), PointLocation::kOutside);
    // Within the bound: each vertex near the dense curve (its chords stray
    // from it by under 1e-6).
    for (const Point2& v : c.outer) EXPECT_LE(DistToRing(v, exact), bound + 1e-6) << tol;
    EXPECT_GE(Area(c), std::fabs(SignedArea(exact)));
  }
}

// A seeded corpus of rings of pieces: B-spline blobs (polynomial and
// rational, cubic and quadratic), rounded rectangles of lines and arcs, and
// disks with round holes; radii 0 to half their size, tolerances 1e-2 to
// 1e-6 of it. Never under: points of each piece,
// and those points moved by the radius (less 2^-30 of it, for the sample's own rounding) in eight
// directions, lie inside; within the bound: vertices (200 spread along the
// outer ring) are within radius + bound of the curve (projected onto it, to
// 1e-12).
TEST(CurvedPolygon, SeededCorpusNeverUnderAndWithinBound) {
  std::mt19937 rng(1224);
  std::uniform_real_distribution<double> u(0, 1);
  int ok = 0;
  for (int trial = 0; trial < 300; ++trial) {
    CurvedPolygon2 shape;
    const int kind = trial % 3;
    if (kind == 0) {
      BSpline2 s;
      s.degree = 2 + trial % 2;
      const int m = 6 + trial % 7;
      for (int k = 0; k < m; ++k) {
        const double a = 2 * kPi * k / m, rad = 0.7 + 0.3 * u(rng);
        s.points.push_back({rad * std::cos(a), rad * std::sin(a)});
      }
      s.points.push_back(s.points.front());
      if (trial % 4 == 0) {
        for (std::size_t k = 0; k < s.points.size(); ++k) s.weights.push_back(0.5 + u(rng));
        s.weights.back() = s.weights.front();
      }
      const int n = static_cast<int>(s.points.size());
      for (int i = 0; i <= s.degree; ++i) s.knots.push_back(0);
      for (int i = 1; i < n - s.degree; ++i) s.knots.push_back(i);
      for (int i = 0; i <= s.degree; ++i) s.knots.push_back(n - s.degree);
      shape.outer = {SplinePiece(s)};
    } else if (kind == 1) {
      const double w = 1 + u(rng), h = 0.5 + u(rng), c = 0.1 + 0.3 * u(rng);
      shape.outer = {LinePiece({c, 0}, {w - c, 0}), ArcPiece({w - c, c}, c, -kPi / 2, kPi / 2),
                     LinePiece({w, c}, {w, h - c}), ArcPiece({w - c, h - c}, c, 0, kPi / 2),
                     LinePiece({w - c, h}, {c, h}), ArcPiece({c, h - c}, c, kPi / 2, kPi / 2),
                     LinePiece({0, h - c}, {0, c}), ArcPiece({c, c}, c, kPi, kPi / 2)};
    } else {
      shape.outer = {ArcPiece({0, 0}, 1, u(rng), 2 * kPi)};
      shape.holes = {{ArcPiece({0.2 * u(rng), 0}, 0.3 + 0.3 * u(rng), 0, -2 * kPi)}};
    }
    const double radius = trial % 5 == 0 ? 0.0 : 0.5 * u(rng);
    const double tol = std::pow(10.0, -2 - 4 * u(rng));
    const RoundedShape2 s = MakeCurvedShape(shape, radius);
    auto c = ConservativePolygon(s, tol, 0, {}, 0);
    if (!c.ok()) {
      // A blob whose curve crosses itself is refused by name; nothing else.
      EXPECT_EQ(c.error().status, Status::kSelfIntersection) << trial << ": " << c.error().message;
      continue;
    }
    ++ok;
    const ConservativePolygon2& cp = c.value();
    EXPECT_LE(cp.bound, tol) << trial;
    std::vector<Bezier2> segs;
    for (const CurvedRing* ring : {&shape.outer, shape.holes.empty() ? nullptr : &shape.holes[0]}) {
      if (!ring) continue;
      for (const CurvePiece& p : *ring) {
        for (Bezier2& b : PieceSegments(p)) segs.push_back(std::move(b));
      }
    }
    for (const Bezier2& b : segs) {
      for (int k = 0; k <= 16; ++k) {
        const Point2 p = Evaluate(b, k / 16.0);
        ASSERT_TRUE(Covered(p, cp.polygon, 0)) << trial;
        for (int d = 0; d < 8 && radius > 0; ++d) {
          const double a = kPi * d / 4, l = radius * (1 - 0x1p-30);
          ASSERT_TRUE(Covered({p.x + l * std::cos(a), p.y + l * std::sin(a)}, cp.polygon, 0))
              << trial;
        }
      }
    }
    // Each vertex within radius + bound of the curve: on every segment whose
    // nearest of 256 samples could hide a nearer point (within the samples'
    // spacing of the best), a ternary search along the sample's two
    // neighbouring intervals.
    std::vector<std::vector<Point2>> samples(segs.size());
    std::vector<double> spacing(segs.size(), 0);
    for (std::size_t j = 0; j < segs.size(); ++j) {
      for (int k = 0; k <= 256; ++k) samples[j].push_back(Evaluate(segs[j], k / 256.0));
      for (int k = 0; k < 256; ++k) {
        spacing[j] = std::max(spacing[j], Dist(samples[j][k], samples[j][k + 1]));
      }
    }
    auto refine = [&](Point2 v, std::size_t j, int arg) {
      double lo = std::max(0, arg - 1) / 256.0, hi = std::min(256, arg + 1) / 256.0;
      for (int it = 0; it < 80; ++it) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (Dist(v, Evaluate(segs[j], m1)) < Dist(v, Evaluate(segs[j], m2))) {
          hi = m2;
        } else {
          lo = m1;
        }
      }
      return Dist(v, Evaluate(segs[j], (lo + hi) / 2));
    };
    auto curve_distance = [&](Point2 v) {
      std::vector<double> near(segs.size(), INFINITY);
      std::vector<int> arg(segs.size(), 0);
      double best = INFINITY;
      for (std::size_t j = 0; j < segs.size(); ++j) {
        for (int k = 0; k <= 256; ++k) {
          const double d = Dist(v, samples[j][k]);
          if (d < near[j]) near[j] = d, arg[j] = k;
        }
        best = std::min(best, near[j]);
      }
      double out = best;
      for (std::size_t j = 0; j < segs.size(); ++j) {
        if (near[j] <= best + spacing[j]) out = std::min(out, refine(v, j, arg[j]));
      }
      return out;
    };
    const std::size_t n = cp.polygon.outer.size(), step = std::max<std::size_t>(1, n / 200);
    for (std::size_t i = 0; i < n; i += step) {
      EXPECT_LE(curve_distance(cp.polygon.outer[i]), radius + cp.bound + 1e-12) << trial;
    }
  }
  EXPECT_GE(ok, 250);
}

}  // namespace
}  // namespace cspace::geometry
