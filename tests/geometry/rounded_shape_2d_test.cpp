// Shapes with round boundaries (rounded_shape_2d.h) and the C-space over them
// (BuildCurvedCspace2): analytic areas, exact containment of points of the
// exact sum, the distance bound, and a seeded corpus of shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/offset_pieces_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::geometry {
namespace {

using testing::Rectangle;
constexpr double kPi = std::numbers::pi;

// Closed membership in a polygon with holes, exact.
bool InsideOrOn(const Point2& p, const PolygonWithHoles& polygon) {
  if (LocatePoint(p, polygon.outer) == PointLocation::kOutside) return false;
  for (const Ring& h : polygon.holes) {
    if (LocatePoint(p, h) == PointLocation::kInside) return false;
  }
  return true;
}

bool InsideOrOn(const Point2& p, const PolygonSet& set) {
  return std::any_of(set.begin(), set.end(),
                     [&](const PolygonWithHoles& q) { return InsideOrOn(p, q); });
}

double SegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Distance from p to the core of the shape (0 inside a polygon core).
double CoreDistance(const Point2& p, const RoundedShape2& s) {
  if (s.core == RoundedShape2::Core::kPoint) return std::hypot(p.x - s.a.x, p.y - s.a.y);
  if (s.core == RoundedShape2::Core::kSegment) return SegmentDistance(p, s.a, s.b);
  if (InsideOrOn(p, s.polygon)) return 0;
  double d = INFINITY;
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      d = std::min(d, SegmentDistance(p, r[i], r[(i + 1) % r.size()]));
    }
  };
  ring(s.polygon.outer);
  for (const Ring& h : s.polygon.holes) ring(h);
  return d;
}

// Points of the exact shape core (+) D_r, computed independently of the
// code under test: circles of radius r about every core vertex (or the
// point, or both segment ends), and offsets by r along every edge's normal.
// Each is within two ulps of the exact sum, well inside the rounding margin.
std::vector<Point2> ExactSumPoints(const RoundedShape2& s, int per_circle) {
  std::vector<Point2> centers;
  std::vector<std::pair<Point2, Point2>> edges;
  if (s.core == RoundedShape2::Core::kPolygon) {
    auto ring = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        centers.push_back(r[i]);
        edges.push_back({r[i], r[(i + 1) % r.size()]});
      }
    };
    ring(s.polygon.outer);
    for (const Ring& h : s.polygon.holes) ring(h);
  } else {
    centers.push_back(s.a);
    if (s.core == RoundedShape2::Core::kSegment) {
      centers.push_back(s.b);
      edges.push_back({s.a, s.b});
      edges.push_back({s.b, s.a});
    }
  }
  std::vector<Point2> out;
  for (const Point2& c : centers) {
    for (int k = 0; k < per_circle; ++k) {
      const double t = 2 * kPi * (k + 0.5) / per_circle;
      out.push_back({c.x + s.radius * std::cos(t), c.y + s.radius * std::sin(t)});
    }
  }
  for (const auto& [a, b] : edges) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const double nx = (b.y - a.y) / len, ny = -(b.x - a.x) / len;  // the right side
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      out.push_back({a.x + t * (b.x - a.x) + s.radius * nx, a.y + t * (b.y - a.y) + s.radius * ny});
    }
  }
  return out;
}

// The conservative polygon's two promises, checked: it contains the exact
// points, and every vertex and edge midpoint lies within radius + bound of
// the core.
void ExpectConservative(const RoundedShape2& s, const ConservativePolygon2& c,
                        const std::string& what, int per_circle = 24) {
  ASSERT_TRUE(ValidatePolygon(c.polygon).ok()) << what;
  for (const Point2& p : ExactSumPoints(s, per_circle)) {
    ASSERT_TRUE(InsideOrOn(p, c.polygon))
        << what << ": exact point (" << p.x << ", " << p.y << ") outside";
  }
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      const Point2 mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
      ASSERT_LE(CoreDistance(a, s), s.radius + c.bound) << what << ": vertex " << i;
      ASSERT_LE(CoreDistance(mid, s), s.radius + c.bound) << what << ": edge " << i;
    }
  };
  ring(c.polygon.outer);
  for (const Ring& h : c.polygon.holes) ring(h);
}

TEST(CircumscribedDisk, ContainsTheDiskWithTheFewestSides) {
  for (double inner : {1e-30, 1e-3, 1.0, 7.25, 1e40}) {
    for (double rel : {1.0, 1e-2, 1e-4, 1e-6, 1e-9}) {
      const double outer = inner * (1 + rel);
      auto d = CircumscribedDisk(inner, outer, 1 << 20);
      ASSERT_TRUE(d.ok()) << inner << " " << rel << ": " << d.error().message;
      const Ring& ring = d.value().ring;
      const std::size_t n = ring.size();
      ASSERT_EQ(n % 4, 0u);
      ASSERT_GE(n, 4u);
      EXPECT_LE(d.value().outer, outer);
      for (std::size_t i = 0; i < n; ++i) {
        const Point2& p = ring[i];
        const Point2& q = ring[(i + 1) % n];
        EXPECT_LE(std::hypot(p.x, p.y), d.value().outer);
        // Distance of the edge's line from the origin, and convexity.
        const long double cross = (long double)p.x * q.y - (long double)p.y * q.x;
        const long double len = std::hypot((long double)q.x - p.x, (long double)q.y - p.y);
        EXPECT_GE(cross / len, inner * (1 - 1e-18L)) << "edge " << i;
        EXPECT_EQ(Orientation(p, q, ring[(i + 2) % n]), 1);
      }
      // Four sides fewer would leave a vertex beyond outer.
      if (n > 4) {
        EXPECT_GT(inner / std::cos(kPi / (n - 4)), outer / (1 + 0x1p-34)) << n;
      }
    }
  }
}

TEST(CircumscribedDisk, RefusesWhatDoublesCannotHold) {
  auto fine = CircumscribedDisk(1.0, 1.0 + 1e-15, 1 << 20);
  ASSERT_FALSE(fine.ok());
  EXPECT_EQ(fine.error().status, Status::kPrecisionExceeded);
  auto many = CircumscribedDisk(1.0, 1.0 + 1e-9, 1000);
  ASSERT_FALSE(many.ok());
  EXPECT_EQ(many.error().status, Status::kLimitExceeded);
  EXPECT_EQ(many.error().limit, Limit::kDiskVertices);
}

TEST(RoundedShape2, DiskAreaAndContainment) {
  for (double r : {1e-6, 0.5, 3.0, 1e9}) {
    const RoundedShape2 disk = MakeDisk({2.5, -1.0}, r);
    auto c = ConservativePolygon(disk, r * 1e-4, 0, {}, 0);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_LE(c.value().bound, r * 1e-4);
    EXPECT_GE(Area(c.value().polygon), kPi * r * r);
    EXPECT_LE(Area(c.value().polygon), kPi * (r + c.value().bound) * (r + c.value().bound));
    ExpectConservative(disk, c.value(), "disk " + std::to_string(r));
  }
}

TEST(RoundedShape2, ConvexPolygonPlusDiskHasTheSteinerArea) {
  // Area of a convex K (+) D_r: A + P r + pi r^2 (Steiner). The polygon lies
  // between that and the same for radius r + bound. The area itself is
  // summed in doubles: 1e-12 relative covers its rounding.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const PolygonWithHoles k = testing::RandomConvexPolygon(rng, 5 + trial * 7, 3, 2, {1, 1});
    const double perimeter = Perimeter(k.outer);
    const double r = 0.05 + 0.1 * trial;
    const RoundedShape2 s = MakeRoundedPolygon(k, r);
    auto c = ConservativePolygon(s, 1e-5, 0, {}, 0);
    ASSERT_TRUE(c.ok()) << c.error().message;
    const double b = r + c.value().bound;
    const double lo = Area(k) + perimeter * r + kPi * r * r;
    const double hi = Area(k) + perimeter * b + kPi * b * b;
    EXPECT_GE(Area(c.value().polygon), lo * (1 - 1e-12)) << trial;
    EXPECT_LE(Area(c.value().polygon), hi * (1 + 1e-12)) << trial;
    ExpectConservative(s, c.value(), "convex " + std::to_string(trial));
  }
}

TEST(RoundedShape2, ReflexCornersGiveNoArc) {
  // An L of area 3 (three unit squares), perimeter 8, five convex corners
  // (quarter turns: five quarter disks) and one reflex corner, where the two
  // offset strips overlap in an r x r square: A + P r + (5 pi / 4 - 1) r^2.
  const PolygonWithHoles l{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {}};
  for (double r : {0.01, 0.2, 0.45}) {
    const RoundedShape2 s = MakeRoundedPolygon(l, r);
    auto c = ConservativePolygon(s, 1e-7, 0, {}, 0);
    ASSERT_TRUE(c.ok()) << c.error().message;
    auto area = [](double q) { return 3 + 8 * q + (5 * kPi / 4 - 1) * q * q; };
    EXPECT_GE(Area(c.value().polygon), area(r) * (1 - 1e-12));
    EXPECT_LE(Area(c.value().polygon), area(r + c.value().bound) * (1 + 1e-12));
    ExpectConservative(s, c.value(), "L " + std::to_string(r));
  }
}

// Found building curved rings (issue 11): a regular octagon with a vertex
// near each edge's midpoint, pushed in by 1e-9 to 1e-13 or left where
// rounding puts it, has near-straight reflex corners; their offset curve came
// out as "0 pieces" (a 422 for a valid shape). Kept as
// tests/data/regressions/issue11_rounded_polygon_near_straight_reflex.json.
TEST(RoundedShape2, NearStraightReflexCornersKeepTheOffset) {
  for (double push : {0.0, -1e-13, -1e-9, -1e-6, -1e-3}) {
    Ring r;
    for (int k = 0; k < 8; ++k) {
      const Point2 a{3 * std::cos(kPi * k / 4), 3 * std::sin(kPi * k / 4)};
      const Point2 b{3 * std::cos(kPi * (k + 1) / 4), 3 * std::sin(kPi * (k + 1) / 4)};
      const Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
      const double l = std::hypot(m.x, m.y);
      r.push_back(a);
      r.push_back({m.x + push * m.x / l, m.y + push * m.y / l});
    }
    const RoundedShape2 s = MakeRoundedPolygon({r, {}}, 0.5);
    auto c = ConservativePolygon(s, 0.1, 0, {}, 0);
    ASSERT_TRUE(c.ok()) << "push " << push << ": " << c.error().message;
    ExpectConservative(s, c.value(), "push " + std::to_string(push));
  }
}

// Found next (issue 11): a polygon with a round hole grown by a radius far
// below its edges (1e-14, as a curved ring's rounding margin is) lost the
// hole: at every reflex corner of the hole the two offset edges are about
// radius x angle apart, below their coordinates' rounding, so they missed
// each other as at a nearly straight corner. Kept as
// tests/data/regressions/issue11_curved_ring_hole_kept.json.
TEST(RoundedShape2, ATinyRadiusKeepsTheHoles) {
  Ring hole;
  for (int k = 0; k < 512; ++k) {
    hole.push_back({5 + 2 * std::cos(-2 * kPi * k / 512), 5 + 2 * std::sin(-2 * kPi * k / 512)});
  }
  const PolygonWithHoles p{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {hole}};
  for (double r : {1e-14, 1e-12, 1e-9}) {
    const RoundedShape2 s = MakeRoundedPolygon(p, r);
    auto c = ConservativePolygon(s, 5e-5, 0, {}, 0);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_EQ(c.value().polygon.holes.size(), 1u) << "radius " << r;
    EXPECT_LE(Area(c.value().polygon), 100 - Area(PolygonWithHoles{hole, {}}) * (1 - 1e-4));
    ExpectConservative(s, c.value(), "radius " + std::to_string(r), 8);
  }
}

TEST(RoundedShape2, HolesShrinkOrFill) {
  // A 10 x 10 square offset by 1: 100 + 40 + pi. A 4 x 4 hole shrinks to
  // 2 x 2 (its corners are reflex for the material: no arcs); a 1 x 1 hole,
  // which no disk of radius 1 fits in, is filled.
  const double outer = 100 + 40 + kPi;
  for (const auto& [side, hole_area] : {std::pair{4.0, 4.0}, std::pair{1.0, 0.0}}) {
    const double lo = 5 - side / 2, hi = 5 + side / 2;
    const PolygonWithHoles p{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                             {{{lo, lo}, {lo, hi}, {hi, hi}, {hi, lo}}}};
    const RoundedShape2 s = MakeRoundedPolygon(p, 1.0);
    auto c = ConservativePolygon(s, 1e-6, 0, {}, 0);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_EQ(c.value().polygon.holes.size(), hole_area > 0 ? 1u : 0u) << side;
    const double b = c.value().bound;
    EXPECT_GE(Area(c.value().polygon), (outer - hole_area) * (1 - 1e-12)) << side;
    // The outer boundary (perimeter 40 + 2 pi) and the hole's (8) move by at most b.
    EXPECT_LE(Area(c.value().polygon), outer - hole_area + (40 + 2 * kPi + 8) * b * (1 + 1e-9))
        << side;
    ExpectConservative(s, c.value(), "hole " + std::to_string(side));
  }
}

TEST(RoundedShape2, CapsuleArea) {
  const RoundedShape2 s = MakeCapsule({-1, 2}, {3, 5}, 0.75);  // length 5
  auto c = ConservativePolygon(s, 1e-6, 0, {}, 0);
  ASSERT_TRUE(c.ok()) << c.error().message;
  const double r = 0.75, b = r + c.value().bound;
  EXPECT_GE(Area(c.value().polygon), 2 * r * 5 + kPi * r * r);
  EXPECT_LE(Area(c.value().polygon), 2 * b * 5 + kPi * b * b);
  ExpectConservative(s, c.value(), "capsule");
}

TEST(RoundedShape2, ErrorsNameTheirInput) {
  auto no_radius = ConservativePolygon(MakeDisk({0, 0}, 0), 1e-3, 0, {}, 4);
  ASSERT_FALSE(no_radius.ok());
  EXPECT_EQ(no_radius.error().status, Status::kZeroArea);
  EXPECT_EQ(no_radius.error().locations.at(0).input, 4);
  auto huge = ConservativePolygon(MakeDisk({0, 0}, 1e70), 1e60, 0, {}, 2);
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().status, Status::kCoordinateTooLarge);
  auto nan = ConservativePolygon(MakeCapsule({0, 0}, {NAN, 1}, 1), 1e-3, 0, {}, 1);
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().status, Status::kNonFiniteCoordinate);
  // Far from the origin, doubles are 2 apart at 1e16: a tolerance of 1e-3
  // is below the rounding margin there.
  auto far = ConservativePolygon(MakeDisk({1e16, 0}, 1), 1e-3, 0, {}, 3);
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().status, Status::kPrecisionExceeded);
  EXPECT_EQ(far.error().locations.at(0).input, 3);
  // A fine tolerance on many sharp corners: past the convolution budget.
  MinkowskiOptions small;
  small.max_convolution_segments = 5000;
  std::mt19937_64 rng(3);
  auto busy = ConservativePolygon(
      MakeRoundedPolygon(testing::RandomStar(rng, 100, 1, 0.2, {0, 0}, 0.8), 0.5), 1e-7, 0, small,
      6);
  ASSERT_FALSE(busy.ok());
  EXPECT_EQ(busy.error().status, Status::kLimitExceeded);
  EXPECT_EQ(busy.error().limit, Limit::kConvolutionSegments);
  EXPECT_EQ(busy.error().locations.at(0).input, 6);
  // Within the budget, but the caller's memory grant refuses the curve: its
  // own error, naming the input. A grant that takes everything is asked for
  // at least the curve's points and both lists of its trimming segments.
  struct Grant final : MemoryGrant {
    std::size_t cap = 0, taken = 0;
    bool Take(std::size_t bytes, const Deadline&) override {
      if (bytes > cap - taken) return false;
      taken += bytes;
      return true;
    }
  } grant;
  MinkowskiOptions granted;
  granted.memory = &grant;
  const RoundedShape2 star =
      MakeRoundedPolygon(testing::RandomStar(rng, 100, 1, 0.2, {0, 0}, 0.8), 0.5);
  auto refused = ConservativePolygon(star, 1e-7, 0, granted, 7);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().limit, Limit::kWorkingMemory);
  EXPECT_EQ(refused.error().locations.at(0).input, 7);
  grant.cap = SIZE_MAX;
  auto made = ConservativePolygon(star, 1e-7, 0, granted, 7);
  ASSERT_TRUE(made.ok());
  EXPECT_GE(grant.taken, 5000 * (sizeof(Point2) + 128)) << grant.taken;
  // A bow-tie core: the validation's own error, naming the input and ring.
  const PolygonWithHoles bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}};
  auto bad = ConservativePolygon(MakeRoundedPolygon(bowtie, 0.1), 1e-3, 0, {}, 5);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().status, Status::kSelfIntersection);
  EXPECT_EQ(bad.error().locations.at(0).input, 5);
}

// A seeded corpus: stars, combs, spirals, squares with holes, convex blobs,
// capsules and disks; radii from tiny to huge against the core, tolerances
// from 1e-2 to 1e-9 of the radius. Every case keeps both promises.
TEST(RoundedShape2, SeededCorpusNeverUnderAndWithinBound) {
  const unsigned seed = 20261216;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  int cases = 0;
  for (int i = 0; i < 300; ++i) {
    const double size = std::pow(10.0, -3 + 6 * u(rng));
    const double radius = size * std::pow(10.0, -3 + 3.5 * u(rng));
    const double tolerance = radius * std::pow(10.0, -2 - 7 * u(rng));
    RoundedShape2 s;
    switch (i % 7) {
      case 0:
        s = MakeRoundedPolygon(testing::RandomStar(rng, 8 + i % 40, size, 0.3, {0, 0}, 0.6),
                               radius);
        break;
      case 1:
        s = MakeRoundedPolygon(testing::Comb(2 + i % 6, size / 10, size, size / 20), radius);
        break;
      case 2:
        s = MakeRoundedPolygon(testing::Spiral(1.5, 24, size / 10), radius);
        break;
      case 3:
        s = MakeRoundedPolygon(testing::SquareWithHoles(2 + i % 3, size, size / 8), radius);
        break;
      case 4:
        s = MakeRoundedPolygon(testing::RandomConvexPolygon(rng, 3 + i % 30, size, size / 3,
                                                            {size * u(rng), -size * u(rng)}),
                               radius);
        break;
      case 5:
        s = MakeCapsule({size * u(rng), size * u(rng)}, {-size * u(rng), size * u(rng)}, radius);
        break;
      default:
        s = MakeDisk({size * (u(rng) - 0.5), size * (u(rng) - 0.5)}, radius);
    }
    auto c = ConservativePolygon(s, tolerance, 0, {}, 0);
    if (!c.ok() && c.error().status == Status::kLimitExceeded) continue;  // too many sides
    ASSERT_TRUE(c.ok()) << "seed " << seed << " case " << i << ": " << c.error().message;
    EXPECT_LE(c.value().bound, tolerance) << "case " << i;
    ExpectConservative(s, c.value(), "seed " + std::to_string(seed) + " case " + std::to_string(i),
                       8);
    ++cases;
  }
  EXPECT_GE(cases, 280);
}

TEST(CurvedCspace2, DiskPlusDiskIsTheDiskOfTheSummedRadii) {
  const Point2 center{3, -2};
  auto cspace =
      BuildCurvedCspace2({MakeDisk(center, 1.25)}, MakeDisk({0.5, 0.5}, 0.5), {0.5, 0.5}, 1e-6);
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  const Cspace2& c = cspace.value();
  EXPECT_TRUE(c.curved);
  EXPECT_LE(c.curve_bound, 1e-6);
  ASSERT_EQ(c.obstacles.size(), 1u);
  const RoundedShape2 exact = MakeDisk(center, 1.75);
  for (const Point2& p : ExactSumPoints(exact, 720)) EXPECT_TRUE(InsideOrOn(p, c.obstacles));
  for (const Point2& v : c.obstacles[0].outer) {
    const double d = std::hypot(v.x - center.x, v.y - center.y);
    EXPECT_GE(d, 1.75);
    EXPECT_LE(d, 1.75 + c.curve_bound);
  }
}

TEST(CurvedCspace2, DiskRobotAmongPolygonsIsTheirOffset) {
  const std::vector<RoundedShape2> obstacles = {
      MakeRoundedPolygon(Rectangle(0, 0, 1, 1), 0),
      MakeRoundedPolygon(PolygonWithHoles{{{3, 0}, {5, 0}, {5, 1}, {4, 1}, {4, 2}, {3, 2}}, {}},
                         0)};
  auto cspace = BuildCurvedCspace2(obstacles, MakeDisk({0, 0}, 0.3), {0, 0}, 1e-6);
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  EXPECT_LE(cspace.value().curve_bound, 1e-6);
  for (const RoundedShape2& o : obstacles) {
    const RoundedShape2 exact = MakeRoundedPolygon(o.polygon, 0.3);
    for (const Point2& p : ExactSumPoints(exact, 64)) {
      EXPECT_TRUE(InsideOrOn(p, cspace.value().obstacles)) << p.x << " " << p.y;
    }
  }
  // Two disjoint offsets; areas 1 + 4 r + pi r^2 and the L's
  // 3 + 8 r + (5 pi / 4 - 1) r^2.
  auto area = [](double r) {
    return 1 + 4 * r + kPi * r * r + 3 + 8 * r + (5 * kPi / 4 - 1) * r * r;
  };
  EXPECT_EQ(cspace.value().obstacles.size(), 2u);
  EXPECT_GE(Area(cspace.value().obstacles), area(0.3) * (1 - 1e-12));
  EXPECT_LE(Area(cspace.value().obstacles), area(0.3 + cspace.value().curve_bound) * (1 + 1e-12));
}

TEST(CurvedCspace2, ACapsuleRobotIsTheOffsetOfTheSweptCore) {
  // A rounded box (+) -(capsule [-0.5, 0.5] x {0}, radius 0.25): the box
  // widened by the segment, [-0.5, 2.5] x [0, 1], offset by 0.5 + 0.25,
  // with the whole tolerance (it was split with the robot's polygon).
  auto cspace = BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 2, 1), 0.5)},
                                   MakeCapsule({-0.5, 0}, {0.5, 0}, 0.25), {0, 0}, 1e-4);
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  EXPECT_LE(cspace.value().curve_bound, 1e-4);
  const RoundedShape2 exact = MakeRoundedPolygon(Rectangle(-0.5, 0, 2.5, 1), 0.75);
  for (const Point2& p : ExactSumPoints(exact, 256)) {
    EXPECT_TRUE(InsideOrOn(p, cspace.value().obstacles));
  }
  for (const Point2& v : cspace.value().obstacles.at(0).outer) {
    EXPECT_LE(CoreDistance(v, exact), 0.75 + cspace.value().curve_bound);
  }
}

// A capsule robot among non-convex polygons with holes, slanted: C = the
// union over t of (P + u + t (v - u)) (+) D_r, u = -a, v = -b. Points of
// the boundary of each (P + u + t (v - u)) (+) D_r for 65 values of t lie
// inside or on the answer; every answer vertex lies within r + bound of
// one of them (up to the t step); the answer's offsets give exact arcs.
TEST(CurvedCspace2, ACapsuleRobotSweepsNonConvexCoresWithHoles) {
  const PolygonWithHoles frame{{{0, 0}, {4, 0}, {4, 4}, {0, 4}},
                               {{{1, 1}, {1, 3}, {3, 3}, {3, 1}}}};
  const PolygonWithHoles ell{{{6, 0}, {9, 0}, {9, 1}, {7, 1}, {7, 3}, {6, 3}}, {}};
  const Point2 a{-0.7, 0.3}, b{0.5, -0.4};
  const double r = 0.2, tolerance = 1e-3;
  auto cspace = BuildCurvedCspace2({MakeRoundedPolygon(frame, 0), MakeRoundedPolygon(ell, 0.1)},
                                   MakeCapsule(a, b, r), {0, 0}, tolerance);
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  const Cspace2& c = cspace.value();
  EXPECT_TRUE(c.curved);
  EXPECT_LE(c.curve_bound, tolerance);
  ASSERT_EQ(c.obstacles.size(), 2u);
  // The frame's hole, 2 x 2, less the segment's extent (1.2 x 0.7) and the
  // diameter 0.4 on each axis, stays open: 0.4 x 0.9.
  EXPECT_EQ(c.obstacles[0].holes.size() + c.obstacles[1].holes.size(), 1u);
  const Point2 u{-a.x, -a.y}, d{a.x - b.x, a.y - b.y};
  constexpr int kSteps = 64;
  auto moved = [&](const PolygonWithHoles& p, double t) {
    return Translate(p, Vector2{u.x + t * d.x, u.y + t * d.y});
  };
  const std::pair<const PolygonWithHoles*, double> cores[] = {{&frame, r}, {&ell, r + 0.1}};
  for (int k = 0; k <= kSteps; ++k) {
    const double t = static_cast<double>(k) / kSteps;
    for (const auto& [core, radius] : cores) {
      const RoundedShape2 placed = MakeRoundedPolygon(moved(*core, t), radius);
      for (const Point2& p : ExactSumPoints(placed, 32)) {
        ASSERT_TRUE(InsideOrOn(p, c.obstacles)) << p.x << " " << p.y << " t " << t;
      }
    }
  }
  const double step = std::hypot(d.x, d.y) / kSteps;
  for (const PolygonWithHoles& o : c.obstacles) {
    std::vector<Point2> vertices = o.outer;
    for (const Ring& h : o.holes) vertices.insert(vertices.end(), h.begin(), h.end());
    for (const Point2& v : vertices) {
      double nearest = INFINITY;
      for (int k = 0; k <= kSteps; ++k) {
        const double t = static_cast<double>(k) / kSteps;
        for (const auto& [core, radius] : cores) {
          const PolygonWithHoles placed = moved(*core, t);
          nearest = std::min(nearest, CoreDistance(v, MakeRoundedPolygon(placed, 0)) - radius);
        }
      }
      EXPECT_LE(nearest, c.curve_bound + step) << v.x << " " << v.y;
    }
  }
  // The capsule's answer is the offsets of the swept cores: exact arcs.
  const OffsetPieces pieces = CurvedObstacles(c, {});
  EXPECT_EQ(pieces.line_rings, 0u);
  EXPECT_GT(pieces.arcs, 8u);
  EXPECT_LT(pieces.bound, 1e-9);
}

// The capsule's swept cores (the convolution's winding region) against an
// independent construction: P + u, P + v and every edge's parallelogram
// united; both grown by r at 1e-7 must have the same area (to their
// bounds' worth), on 30 seeded stars, spiky ones and a frame with a hole,
// and capsules of every slant.
TEST(CurvedCspace2, ACapsuleSweepEqualsTheUnionOfItsParallelograms) {
  std::mt19937_64 rng(1931);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  const PolygonWithHoles frame{{{0, 0}, {3, 0}, {3, 3}, {0, 3}},
                               {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}};
  for (int index = 0; index < 30; ++index) {
    SCOPED_TRACE("case " + std::to_string(index));
    const PolygonWithHoles core = index % 5 == 4 ? frame
                                                 : testing::RandomStar(rng, 12 + index * 2, 2, 0.3,
                                                                       {0, 0}, index % 2 ? 0.7 : 0);
    const Point2 a{u01(rng), u01(rng)},
        b = index % 7 == 3 ? Point2{a.x + 1, a.y} : Point2{u01(rng), u01(rng)};
    const double r = 0.05, tolerance = 1e-7;
    auto swept =
        BuildCurvedCspace2({MakeRoundedPolygon(core, 0)}, MakeCapsule(a, b, r), {0, 0}, tolerance);
    ASSERT_TRUE(swept.ok()) << swept.error().message;
    // The parallelograms: P + u, P + v and e (+) S for each edge e.
    const Point2 u{-a.x, -a.y}, v{-b.x, -b.y};
    std::vector<PolygonWithHoles> parts = {Translate(core, Vector2{u.x, u.y}),
                                           Translate(core, Vector2{v.x, v.y})};
    auto sweep = [&](const Ring& ring) {
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const Point2 &e0 = ring[k], &e1 = ring[(k + 1) % ring.size()];
        Ring quad = {{e0.x + u.x, e0.y + u.y},
                     {e1.x + u.x, e1.y + u.y},
                     {e1.x + v.x, e1.y + v.y},
                     {e0.x + v.x, e0.y + v.y}};
        const int turn = Orientation(quad[0], quad[1], quad[2]);
        if (turn == 0) continue;
        if (turn < 0) std::reverse(quad.begin(), quad.end());
        parts.push_back({quad, {}});
      }
    };
    sweep(core.outer);
    for (const Ring& h : core.holes) sweep(h);
    auto united = UnionPolygons(parts);
    ASSERT_TRUE(united.ok());
    std::vector<PolygonWithHoles> grown;
    for (const PolygonWithHoles& q : united.value()) {
      auto g = ConservativePolygon(MakeRoundedPolygon(q, r), tolerance, 0, {}, 0);
      ASSERT_TRUE(g.ok()) << g.error().message;
      grown.push_back(g.value().polygon);
    }
    auto oracle = UnionPolygons(grown);
    ASSERT_TRUE(oracle.ok());
    // Each lies between the exact area and that plus its perimeter times
    // its bound (at most the tolerance).
    double perimeter = 0;
    for (const PolygonWithHoles& q : oracle.value()) {
      perimeter += Perimeter(q.outer);
      for (const Ring& h : q.holes) perimeter += Perimeter(h);
    }
    const double want = Area(oracle.value()), got = Area(swept.value().obstacles);
    EXPECT_NEAR(got, want, 2 * perimeter * tolerance);
    EXPECT_EQ(swept.value().obstacles.size(), oracle.value().size());
  }
}

TEST(CurvedCspace2, ARoundedPolygonRobotIsTheOffsetOfTheCoreSums) {
  // Rounded box obstacles (radius 0.5, and 0 for the second) and a rounded
  // square robot [-0.25, 0.25]^2 of radius 0.25: C_i = (B_i (+) -Q) grown by
  // r_i + 0.25, each with the whole tolerance.
  const RoundedShape2 robot = MakeRoundedPolygon(Rectangle(-0.25, -0.25, 0.25, 0.25), 0.25);
  auto cspace = BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 2, 1), 0.5),
                                    MakeRoundedPolygon(Rectangle(5, 0, 6, 1), 0)},
                                   robot, {0, 0}, 1e-4);
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  EXPECT_TRUE(cspace.value().curved);
  EXPECT_LE(cspace.value().curve_bound, 1e-4);
  ASSERT_EQ(cspace.value().obstacles.size(), 2u);
  const RoundedShape2 exact[] = {MakeRoundedPolygon(Rectangle(-0.25, -0.25, 2.25, 1.25), 0.75),
                                 MakeRoundedPolygon(Rectangle(4.75, -0.25, 6.25, 1.25), 0.25)};
  for (const RoundedShape2& e : exact) {
    for (const Point2& p : ExactSumPoints(e, 256)) {
      EXPECT_TRUE(InsideOrOn(p, cspace.value().obstacles));
    }
  }
  // Steiner areas: w h + 2 (w + h) r + pi r^2, plus at most the bound's worth.
  auto area = [](double w, double h, double r) { return w * h + 2 * (w + h) * r + kPi * r * r; };
  const double b = cspace.value().curve_bound;
  EXPECT_GE(Area(cspace.value().obstacles), area(2.5, 1.5, 0.75) + area(1.5, 1.5, 0.25));
  EXPECT_LE(Area(cspace.value().obstacles), area(2.5, 1.5, 0.75 + b) + area(1.5, 1.5, 0.25 + b));
  // A curved ring robot (the unit disk as one arc) takes the same path, its
  // polygon's bound and margin added to the offset's.
  const RoundedShape2 ring = MakeCurvedShape({{ArcPiece({0, 0}, 1, 0, 2 * kPi)}, {}}, 0);
  auto around =
      BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 2, 1), 0)}, ring, {0, 0}, 1e-4);
  ASSERT_TRUE(around.ok()) << around.error().message;
  EXPECT_LE(around.value().curve_bound, 1e-4);
  EXPECT_GE(Area(around.value().obstacles), area(2, 1, 1));
  EXPECT_LE(Area(around.value().obstacles), area(2, 1, 1 + around.value().curve_bound));
  // An invalid robot core is named as the robot.
  const RoundedShape2 bowtie = MakeRoundedPolygon({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}}, 0.1);
  auto bad =
      BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 2, 1), 0)}, bowtie, {0, 0}, 1e-4);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().locations.at(0).input, RobotInput(1));
}

TEST(CurvedCspace2, ADiskRobotGrowsEachObstacleByItsRadius) {
  // A rounded box (+) a disk robot: the offset of the box by 0.5 + 0.25,
  // one offset with the whole tolerance.
  auto cspace = BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 2, 1), 0.5)},
                                   MakeDisk({0, 0}, 0.25), {0, 0}, 1e-4);
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  EXPECT_LE(cspace.value().curve_bound, 1e-4);
  const RoundedShape2 exact = MakeRoundedPolygon(Rectangle(0, 0, 2, 1), 0.75);
  for (const Point2& p : ExactSumPoints(exact, 256)) {
    EXPECT_TRUE(InsideOrOn(p, cspace.value().obstacles));
  }
  for (const Point2& v : cspace.value().obstacles.at(0).outer) {
    EXPECT_LE(CoreDistance(v, exact), 0.75 + cspace.value().curve_bound);
  }
}

TEST(CurvedCspace2, PolygonsOnlyAreNotCurved) {
  auto cspace =
      BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 1, 1), 0)},
                         MakeRoundedPolygon(Rectangle(-0.5, -0.5, 0.5, 0.5), 0), {0, 0}, 1e-6);
  ASSERT_TRUE(cspace.ok());
  EXPECT_FALSE(cspace.value().curved);
  EXPECT_EQ(cspace.value().curve_bound, 0.0);
  EXPECT_DOUBLE_EQ(Area(cspace.value().obstacles), 4.0);
}

TEST(CurvedCspace2, ARobotErrorNamesTheRobot) {
  auto cspace = BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 1, 1), 0)},
                                   MakeDisk({0, 0}, -1), {0, 0}, 1e-6);
  ASSERT_FALSE(cspace.ok());
  EXPECT_EQ(cspace.error().locations.at(0).input, RobotInput(1));
}

// --- C-obstacles as lines and exact arcs (OffsetBoundaryPieces) ---

// Points along a line or arc piece, its ends included.
std::vector<Point2> PiecePoints(const CurvePiece& p, int per_piece) {
  std::vector<Point2> out;
  for (int k = 0; k <= per_piece; ++k) {
    const double t = static_cast<double>(k) / per_piece;
    if (p.kind == CurvePiece::Kind::kLine) {
      out.push_back({p.a.x + t * (p.b.x - p.a.x), p.a.y + t * (p.b.y - p.a.y)});
    } else {
      const double a = p.start + t * p.sweep;
      out.push_back({p.center.x + p.radius * std::cos(a), p.center.y + p.radius * std::sin(a)});
    }
  }
  return out;
}

// The winding number of a ring of lines and arcs about p, written here
// apart from the code under test: each arc cut into pieces of at most
// pi / 16, a piece's chord angle corrected by a turn when p lies between
// the chord and the arc (inside the circle, right of the chord).
double CurvedWinding(const Point2& p, const CurvedRing& ring) {
  double turn = 0;
  auto chord = [&](Point2 a, Point2 b) {
    const double ax = a.x - p.x, ay = a.y - p.y, bx = b.x - p.x, by = b.y - p.y;
    return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  };
  for (const CurvePiece& piece : ring) {
    if (piece.kind == CurvePiece::Kind::kLine) {
      turn += chord(piece.a, piece.b);
      continue;
    }
    const int parts = static_cast<int>(std::ceil(std::fabs(piece.sweep) / (kPi / 16)));
    const Point2& c = piece.center;
    const bool in_circle = std::hypot(p.x - c.x, p.y - c.y) < piece.radius;
    for (int k = 0; k < parts; ++k) {
      const double t0 = piece.start + piece.sweep * k / parts;
      const double t1 = piece.start + piece.sweep * (k + 1) / parts;
      const Point2 a{c.x + piece.radius * std::cos(t0), c.y + piece.radius * std::sin(t0)};
      const Point2 b{c.x + piece.radius * std::cos(t1), c.y + piece.radius * std::sin(t1)};
      turn += chord(a, b);
      const double side = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      if (in_circle && side < 0) turn += 2 * kPi;
    }
  }
  return turn / (2 * kPi);
}

// Within `near` of a piece of the region's boundary, or inside it.
bool InsideOrOnPieces(const Point2& p, const std::vector<CurvedPolygon2>& region, double near) {
  for (const CurvedPolygon2& c : region) {
    // Outside the outer ring's box (arcs: their whole circles) and not near it.
    Box2 box{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const CurvePiece& piece : c.outer) {
      const Box2 b = piece.kind == CurvePiece::Kind::kLine
                         ? BoundingBox(Ring{piece.a, piece.b})
                         : Box2{piece.center.x - piece.radius, piece.center.y - piece.radius,
                                piece.center.x + piece.radius, piece.center.y + piece.radius};
      box = Union(box, b);
    }
    if (p.x < box.x0 - near || p.x > box.x1 + near || p.y < box.y0 - near || p.y > box.y1 + near)
      continue;
    double winding = 0;
    std::vector<const CurvedRing*> rings = {&c.outer};
    for (const CurvedRing& h : c.holes) rings.push_back(&h);
    for (const CurvedRing* r : rings) {
      for (const CurvePiece& piece : *r) {
        if (piece.kind == CurvePiece::Kind::kLine && SegmentDistance(p, piece.a, piece.b) <= near)
          return true;
        if (piece.kind == CurvePiece::Kind::kArc) {
          const double d = std::hypot(p.x - piece.center.x, p.y - piece.center.y);
          const double along = std::atan2(p.y - piece.center.y, p.x - piece.center.x);
          const double into = std::fmod(std::fmod(along - piece.start, 2 * kPi) + 2 * kPi, 2 * kPi);
          if (std::fabs(d - piece.radius) <= near && into <= piece.sweep + 1e-12) return true;
        }
      }
      winding += CurvedWinding(p, *r);
    }
    if (std::lround(winding) != 0) return true;
  }
  return false;
}

// The pieces' promises: every exact point of the union of `shapes` inside or
// on them; every point of a piece outside the exact union (at least the
// radius from every core) and within the bound of it; the rings valid as
// input rings (joined to 1e-9 of their size).
void ExpectPiecesConservative(const std::vector<RoundedShape2>& shapes, const OffsetPieces& pieces,
                              double magnitude, const std::string& what, int per_circle = 16) {
  for (const CurvedPolygon2& c : pieces.polygons) {
    ASSERT_TRUE(ValidateCurvedPolygon(c, 0).ok()) << what;
  }
  const double near = 0x1p-40 * magnitude;
  for (const RoundedShape2& s : shapes) {
    for (const Point2& p : ExactSumPoints(s, per_circle)) {
      ASSERT_TRUE(InsideOrOnPieces(p, pieces.polygons, near))
          << what << ": exact point (" << p.x << ", " << p.y << ") outside";
    }
  }
  for (const CurvedPolygon2& c : pieces.polygons) {
    std::vector<const CurvedRing*> rings = {&c.outer};
    for (const CurvedRing& h : c.holes) rings.push_back(&h);
    for (const CurvedRing* r : rings) {
      for (const CurvePiece& piece : *r) {
        for (const Point2& x : PiecePoints(piece, 6)) {
          double gap = INFINITY;  // how far outside the exact union x lies
          for (const RoundedShape2& s : shapes) gap = std::min(gap, CoreDistance(x, s) - s.radius);
          ASSERT_GE(gap, 0) << what << ": a piece's point inside the exact union";
          ASSERT_LE(gap, pieces.bound) << what << ": a piece's point beyond the bound";
        }
      }
    }
  }
}

OffsetPieces PiecesOf(const Result<Cspace2>& cspace) {
  EXPECT_TRUE(cspace.ok()) << cspace.error().message;
  return CurvedObstacles(cspace.value());
}

TEST(OffsetPieces, ConvexPolygonPlusDiskIsItsEdgesAndArcs) {
  std::mt19937_64 rng(7);
  for (int n : {3, 7, 64, 1000}) {
    const PolygonWithHoles core = testing::RandomConvexPolygon(rng, n, 2, 1, {1, -1});
    const double r = 0.125;
    auto cspace =
        BuildCurvedCspace2({MakeRoundedPolygon(core, 0)}, MakeDisk({0, 0}, r), {0, 0}, 1e-6);
    const OffsetPieces pieces = PiecesOf(cspace);
    const std::size_t m = core.outer.size();
    EXPECT_EQ(pieces.lines, m);
    EXPECT_EQ(pieces.arcs, m);
    EXPECT_EQ(pieces.line_rings, 0u);
    EXPECT_LE(pieces.bound, 1e-12);
    double perimeter = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const Point2& a = core.outer[i];
      const Point2& b = core.outer[(i + 1) % m];
      perimeter += std::hypot(b.x - a.x, b.y - a.y);
    }
    const double exact = Area(core) + perimeter * r + kPi * r * r;
    ASSERT_EQ(pieces.polygons.size(), 1u);
    const double area = CurvedRingArea(pieces.polygons[0].outer);
    EXPECT_GE(area, exact * (1 - 1e-13)) << n;
    EXPECT_LE(area, exact * (1 + 1e-12)) << n;
    ExpectPiecesConservative({MakeRoundedPolygon(core, r)}, pieces, 4,
                             "convex " + std::to_string(n));
  }
}

TEST(OffsetPieces, ReflexCornersGiveNoArcAndHolesKeepTheirs) {
  // The L of DiskRobotAmongPolygonsIsTheirOffset: five convex corners, one
  // reflex; area 3 + 8 r + (5 pi / 4 - 1) r^2.
  const PolygonWithHoles l{{{3, 0}, {5, 0}, {5, 1}, {4, 1}, {4, 2}, {3, 2}}, {}};
  const double r = 0.3;
  const OffsetPieces pieces =
      PiecesOf(BuildCurvedCspace2({MakeRoundedPolygon(l, 0)}, MakeDisk({0, 0}, r), {0, 0}, 1e-6));
  EXPECT_EQ(pieces.arcs, 5u);
  EXPECT_EQ(pieces.lines, 6u);
  auto l_area = [](double t) { return 3 + 8 * t + (5 * kPi / 4 - 1) * t * t; };
  EXPECT_GE(CurvedRingArea(pieces.polygons.at(0).outer), l_area(r) * (1 - 1e-14));
  EXPECT_LE(CurvedRingArea(pieces.polygons.at(0).outer), l_area(r + pieces.bound) * (1 + 1e-14));
  ExpectPiecesConservative({MakeRoundedPolygon(l, r)}, pieces, 5, "L", 64);
  // A square ring: the hole's offset is a smaller square with square
  // corners (its corners are reflex for the material).
  const PolygonWithHoles frame = testing::SquareWithHoles(1, 10, 4);
  const OffsetPieces framed = PiecesOf(
      BuildCurvedCspace2({MakeRoundedPolygon(frame, 0)}, MakeDisk({0, 0}, 0.5), {0, 0}, 1e-6));
  ASSERT_EQ(framed.polygons.size(), 1u);
  ASSERT_EQ(framed.polygons[0].holes.size(), 1u);
  EXPECT_EQ(framed.arcs, 4u);
  EXPECT_EQ(framed.lines, 8u);
  double area = CurvedRingArea(framed.polygons[0].outer);
  for (const CurvedRing& h : framed.polygons[0].holes) area += CurvedRingArea(h);
  // The outer square grown (100 + 40 t + pi t^2), less the 4 x 4 hole shrunk
  // to (4 - 2 t)^2.
  auto frame_area = [](double t) { return 100 + 40 * t + kPi * t * t - (4 - 2 * t) * (4 - 2 * t); };
  EXPECT_GE(area, frame_area(0.5) * (1 - 1e-14));
  EXPECT_LE(area, frame_area(0.5 + framed.bound) * (1 + 1e-14));
  ExpectPiecesConservative({MakeRoundedPolygon(frame, 0.5)}, framed, 10, "frame", 64);
}

TEST(OffsetPieces, ADiskAmongDisksIsArcsOnly) {
  const std::vector<RoundedShape2> disks = {MakeDisk({0, 0}, 1), MakeDisk({1.5, 0}, 0.5),
                                            MakeDisk({10, 10}, 2)};
  const OffsetPieces pieces =
      PiecesOf(BuildCurvedCspace2(disks, MakeDisk({0, 0}, 0.25), {0, 0}, 1e-6));
  EXPECT_EQ(pieces.lines, 0u);
  EXPECT_EQ(pieces.arcs, 3u);  // two crossing circles, and a full one
  std::vector<RoundedShape2> grown = disks;
  for (RoundedShape2& d : grown) d.radius += 0.25;
  ExpectPiecesConservative(grown, pieces, 13, "disks", 256);
  // Two disks of radii 1.25 and 0.75, 1.5 apart, less their lens; and one of 2.25.
  const double r1 = 1.25, r2 = 0.75, d = 1.5;
  const double lens =
      r1 * r1 * std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1)) +
      r2 * r2 * std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2)) -
      0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
  double area = 0;
  for (const CurvedPolygon2& c : pieces.polygons) area += CurvedRingArea(c.outer);
  const double exact = kPi * (r1 * r1 + r2 * r2 + 2.25 * 2.25) - lens;
  EXPECT_GE(area, exact * (1 - 1e-14));
  // Each radius grown by the bound adds at most the grown perimeters' worth.
  EXPECT_LE(area, exact + 2 * kPi * (r1 + r2 + 2.25 + 1) * pieces.bound);
}

// A robot bounded by a ring of pieces is its polygon first, so the
// C-obstacles are offsets of the box by that polygon, which lies up to its
// bound beyond the circle: their arcs would claim a bound of 2^-43 of the
// magnitude while the exact C-obstacle is farther. They are not kept as
// offsets; the rings come back as the polygon's edges, with its bound
// (regression issue11_curved_robot_arcs_bound.json).
TEST(OffsetPieces, ACurvedRobotGivesThePolygonsEdges) {
  CurvedPolygon2 circle;
  circle.outer = {ArcPiece({0, 0}, 0.5, 0, 2 * kPi)};
  const auto cspace = BuildCurvedCspace2({MakeRoundedPolygon(Rectangle(0, 0, 1, 1), 0)},
                                         MakeCurvedShape(circle, 0.25), {0, 0}, 1e-3);
  const OffsetPieces pieces = PiecesOf(cspace);
  EXPECT_TRUE(cspace.value().offsets.empty());
  EXPECT_EQ(pieces.arcs, 0u);
  EXPECT_EQ(pieces.line_rings, 1u);
  EXPECT_EQ(pieces.bound, cspace.value().curve_bound);
  ExpectPiecesConservative({MakeRoundedPolygon(Rectangle(0, 0, 1, 1), 0.75)}, pieces, 2, "circle",
                           64);
}

// Needles whose rings fail the certificate at every polygon tolerance: the
// answer falls back to a polygon's edges, and that polygon must be one within
// the tolerance asked for, not the coarse one the pieces started from
// (regression: the coarsest kept the tie).
TEST(OffsetPieces, AFallbackKeepsTheTolerance) {
  std::mt19937_64 rng(7);
  const PolygonWithHoles star = testing::RandomStar(rng, 2000, 1, 0.3, {0, 0}, 0.7);
  const RoundedShape2 shape = MakeRoundedPolygon(ValidatePolygon(star).value(), 0.04);
  const double tolerance = 1e-4;
  auto pieces = OffsetUnionPieces({shape}, tolerance, 100 * tolerance, ShapeMagnitude(shape));
  ASSERT_TRUE(pieces.ok()) << pieces.error().message;
  EXPECT_LE(pieces.value().bound, tolerance);
}

// Needle stars grown by 2 % of their size at 1e-3 of it (cspace-bench
// curved's stars): between two needle tips Q's tangent polylines, coarser
// than the arcs, let a short piece of the side edge's offset poke out, while
// the exact arcs cross before it. That piece runs backwards between its
// joints; it is dropped and the arcs joined, so the rings are certified
// from Q itself (they were given as Q's edges, and the retries from finer
// polygons took 9 to 16 times as long).
TEST(OffsetPieces, AnOffsetPokingOutBetweenTwoPolylinesIsDropped) {
  std::mt19937_64 rng(7);
  const PolygonWithHoles s200 = testing::RandomStar(rng, 200, 1, 0.3, {0, 0}, 0.6);
  const PolygonWithHoles s2000 = testing::RandomStar(rng, 2000, 1, 0.3, {0, 0}, 0.7);
  for (const PolygonWithHoles* star : {&s200, &s2000}) {
    const Box2 box = BoundingBox(star->outer);
    const double size = std::max(box.x1 - box.x0, box.y1 - box.y0);
    const RoundedShape2 shape = MakeRoundedPolygon(ValidatePolygon(*star).value(), 0.02 * size);
    const double magnitude = ShapeMagnitude(shape);
    const auto q = ConservativePolygon(shape, 1e-3 * size, magnitude, {}, 0);
    ASSERT_TRUE(q.ok());
    const OffsetPieces pieces =
        OffsetBoundaryPieces({q.value().offset}, {q.value().polygon}, q.value().bound, magnitude);
    const std::string what = std::to_string(star->outer.size()) + "-point star";
    EXPECT_EQ(pieces.line_rings, 0u) << what;
    EXPECT_LT(pieces.bound, 1e-12) << what;
    ExpectPiecesConservative({shape}, pieces, magnitude, what, 4);
  }
}

// The seeded corpus of SeededCorpusNeverUnderAndWithinBound as obstacles of
// a disk robot, one to three at a time (their offsets overlap): both
// promises on every case, the rings certified nearly always, and at most
// three pieces per input vertex.
TEST(OffsetPieces, SeededCorpusNeverUnderAndWithinBound) {
  const unsigned seed = 20261225;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::size_t rings = 0, line_rings = 0, pieces_total = 0, vertices = 0;
  int cases = 0;
  for (int i = 0; i < 300; ++i) {
    const double size = std::pow(10.0, -3 + 6 * u(rng));
    const double radius = size * std::pow(10.0, -3 + 3.5 * u(rng));
    const double tolerance = radius * std::pow(10.0, -2 - 7 * u(rng));
    std::vector<RoundedShape2> obstacles;
    for (int k = 0; k <= i % 3; ++k) {
      const Vector2 at{size * 2 * (u(rng) - 0.5), size * 2 * (u(rng) - 0.5)};
      PolygonWithHoles p;
      switch ((i + k) % 5) {
        case 0:
          p = testing::RandomStar(rng, 8 + i % 40, size, 0.3, {0, 0}, 0.6);
          break;
        case 1:
          p = testing::Comb(2 + i % 6, size / 10, size, size / 20);
          break;
        case 2:
          p = testing::Spiral(1.5, 24, size / 10);
          break;
        case 3:
          p = testing::SquareWithHoles(2 + i % 3, size, size / 8);
          break;
        default:
          p = testing::RandomConvexPolygon(rng, 3 + i % 30, size, size / 3, {0, 0});
      }
      obstacles.push_back(Translated(MakeRoundedPolygon(std::move(p), 0), at));
      if (k == 1 && i % 6 == 1) obstacles.back() = MakeDisk({at.x, at.y}, radius);
    }
    auto cspace = BuildCurvedCspace2(obstacles, MakeDisk({0, 0}, radius), {0, 0}, tolerance);
    if (!cspace.ok() && cspace.error().status == Status::kLimitExceeded) continue;
    ASSERT_TRUE(cspace.ok()) << "seed " << seed << " case " << i << ": " << cspace.error().message;
    const OffsetPieces pieces = CurvedObstacles(cspace.value());
    std::vector<RoundedShape2> exact = obstacles;
    for (RoundedShape2& o : exact) {
      o.radius += radius;
      vertices += o.polygon.outer.size();
      for (const Ring& h : o.polygon.holes) vertices += h.size();
    }
    ExpectPiecesConservative(exact, pieces, cspace.value().magnitude,
                             "seed " + std::to_string(seed) + " case " + std::to_string(i), 4);
    for (const CurvedPolygon2& c : pieces.polygons) rings += 1 + c.holes.size();
    line_rings += pieces.line_rings;
    pieces_total += pieces.lines + pieces.arcs;
    ++cases;
  }
  EXPECT_GE(cases, 280);
  std::printf("rings %zu, as lines %zu; pieces %zu for %zu input vertices\n", rings, line_rings,
              pieces_total, vertices);
  EXPECT_LE(line_rings * 50, rings);              // 98 % certified
  EXPECT_LE(pieces_total, 3 * vertices + cases);  // 3 a vertex (and a disk's one)
}

}  // namespace
}  // namespace cspace::geometry
