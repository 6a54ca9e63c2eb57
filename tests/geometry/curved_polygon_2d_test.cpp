// Regions bounded by lines, arcs and B-splines (curved_polygon_2d.h) and
// their conservative polygons: analytic areas of a disk, a square with a
// round hole and a rounded curved shape; points of the exact boundary inside
// (up to the stated rounding margin); every vertex within the bound of the
// exact boundary; errors that name the piece.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"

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
  const Bezier2 dummy;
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
