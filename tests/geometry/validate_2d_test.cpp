#include "cspace/geometry/validate_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry {
namespace {

PolygonWithHoles Poly(Ring outer, std::vector<Ring> holes = {}) {
  return {std::move(outer), std::move(holes)};
}

const Ring kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};

Status StatusOf(const PolygonWithHoles& p) {
  auto r = ValidatePolygon(p);
  return r.ok() ? Status::kOk : r.error().status;
}

TEST(Validate, AcceptsSquareAndKeepsCounterClockwise) {
  auto r = ValidatePolygon(Poly(kSquare));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r.value().outer, kSquare);
}

TEST(Validate, ReversesClockwiseOuterAndCounterClockwiseHoles) {
  Ring cw(kSquare.rbegin(), kSquare.rend());
  Ring ccw_hole = {{2, 2}, {4, 2}, {4, 4}, {2, 4}};
  auto r = ValidatePolygon(Poly(cw, {ccw_hole}));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GT(SignedArea(r.value().outer), 0);
  ASSERT_EQ(r.value().holes.size(), 1u);
  EXPECT_LT(SignedArea(r.value().holes[0]), 0);
  EXPECT_DOUBLE_EQ(Area(r.value()), 100.0 - 4.0);
}

TEST(Validate, RemovesConsecutiveDuplicatesAndClosingVertex) {
  auto r = ValidatePolygon(Poly({{0, 0}, {0, 0}, {4, 0}, {4, 3}, {4, 3}, {0, 0}}));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r.value().outer.size(), 3u);
}

TEST(Validate, TooFewDistinctVertices) {
  auto r = ValidatePolygon(Poly({{0, 0}, {1, 0}, {1, 0}, {0, 0}}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kTooFewVertices);
  EXPECT_EQ(r.error().locations.at(0), (Location{0, Location::kOuterRing, -1}));
}

TEST(Validate, NonFiniteCoordinateNamesTheVertex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto r = ValidatePolygon(Poly(kSquare, {{{1, 1}, {2, 1}, {nan, 2}}}), 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kNonFiniteCoordinate);
  EXPECT_EQ(r.error().locations.at(0), (Location{1, 0, 2}));
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {std::numeric_limits<double>::infinity(), 0}, {0, 1}})),
            Status::kNonFiniteCoordinate);
}

TEST(Validate, CoordinateTooLarge) {
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {1e101, 0}, {0, 1}})), Status::kCoordinateTooLarge);
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {1e99, 0}, {0, 1e99}})), Status::kOk);
}

TEST(Validate, ZeroArea) {
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {1, 1}, {2, 2}})), Status::kZeroArea);
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {2, 2}, {1, 1}, {3, 3}})), Status::kZeroArea);
}

TEST(Validate, BowtieNamesBothEdges) {
  auto r = ValidatePolygon(Poly({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kSelfIntersection);
  ASSERT_EQ(r.error().locations.size(), 2u);
  EXPECT_EQ(r.error().locations[0].vertex, 0);
  EXPECT_EQ(r.error().locations[1].vertex, 2);
  EXPECT_NE(r.error().message.find("edge 0 (vertex 0 to 1)"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("edge 2 (vertex 2 to 3)"), std::string::npos)
      << r.error().message;
}

TEST(Validate, EdgeIndicesRefertoTheInputNumbering) {
  // The duplicate at index 1 is dropped; the crossing edges are still named
  // by their input indices 0 and 3.
  auto r = ValidatePolygon(Poly({{0, 0}, {0, 0}, {1, 1}, {1, 0}, {0, 1}}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().locations[0].vertex, 0);
  EXPECT_EQ(r.error().locations[1].vertex, 3);
}

TEST(Validate, VertexTouchingAnEdgeIsSelfIntersection) {
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}})), Status::kSelfIntersection);
}

TEST(Validate, RepeatedVertexIsSelfIntersection) {
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}})),
            Status::kSelfIntersection);
}

TEST(Validate, SpikeBackAlongAnEdgeIsSelfIntersection) {
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {4, 0}, {2, 0}, {2, 3}})), Status::kSelfIntersection);
}

TEST(Validate, CollinearVerticesAreAllowed) {
  EXPECT_EQ(StatusOf(Poly({{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}})), Status::kOk);
}

TEST(Validate, HoleOutsideOrMeetingTheOuterRing) {
  EXPECT_EQ(StatusOf(Poly(kSquare, {{{20, 20}, {21, 20}, {21, 21}}})), Status::kHoleNotInside);
  EXPECT_EQ(StatusOf(Poly(kSquare, {{{5, 5}, {15, 5}, {15, 6}}})), Status::kHoleNotInside);
  // Touching the outer ring at one vertex is not strictly inside.
  auto r = ValidatePolygon(Poly(kSquare, {{{0, 5}, {5, 4}, {5, 6}}}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kHoleNotInside);
  EXPECT_EQ(r.error().locations[0].ring, Location::kOuterRing);
  EXPECT_EQ(r.error().locations[1].ring, 0);
}

TEST(Validate, HolesThatMeetOrNest) {
  const Ring h1 = {{1, 1}, {5, 1}, {5, 5}, {1, 5}};
  EXPECT_EQ(StatusOf(Poly(kSquare, {h1, {{4, 4}, {8, 4}, {8, 8}}})), Status::kHolesIntersect);
  EXPECT_EQ(StatusOf(Poly(kSquare, {h1, {{5, 1}, {8, 1}, {8, 3}}})), Status::kHolesIntersect);
  auto nested = ValidatePolygon(Poly(kSquare, {h1, {{2, 2}, {3, 2}, {3, 3}}}));
  ASSERT_FALSE(nested.ok());
  EXPECT_EQ(nested.error().status, Status::kHolesIntersect);
  EXPECT_EQ(nested.error().locations[0].ring, 1);
  EXPECT_EQ(StatusOf(Poly(kSquare, {h1, {{6, 6}, {8, 6}, {8, 8}}})), Status::kOk);
}

TEST(Validate, SelfIntersectingHole) {
  auto r = ValidatePolygon(Poly(kSquare, {{{1, 1}, {3, 3}, {3, 1}, {1, 3}}}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kSelfIntersection);
  EXPECT_EQ(r.error().locations[0].ring, 0);
}

// The sweep must agree with the all-pairs definition of a simple ring. Small
// integer grids make collinear overlaps, touching vertices and shared
// endpoints common.
bool BruteForceSimple(const Ring& ring) {
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const SegmentContact c =
          ClassifySegments(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]);
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (c == SegmentContact::kNone || (adjacent && c == SegmentContact::kTouch)) continue;
      return false;
    }
  }
  return true;
}

TEST(Validate, SweepAgreesWithAllPairsOnRandomGridRings) {
  const uint64_t seed = 7;
  std::mt19937_64 rng(seed);
  int simple = 0, not_simple = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 7);
    const int grid = 2 + static_cast<int>(rng() % 5);
    Ring ring;
    for (int i = 0; i < n; ++i) {
      const Point2 p{double(rng() % grid), double(rng() % grid)};
      if (ring.empty() || !(ring.back() == p)) ring.push_back(p);
    }
    while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    auto r = ValidatePolygon(Poly(ring));
    if (!r.ok() &&
        (r.error().status == Status::kTooFewVertices || r.error().status == Status::kZeroArea)) {
      continue;
    }
    const bool expected = BruteForceSimple(ring);
    ASSERT_EQ(r.ok(), expected) << "seed " << seed << " trial " << trial
                                << (r.ok() ? "" : ": " + r.error().message);
    (expected ? simple : not_simple)++;
  }
  EXPECT_GT(simple, 1000);
  EXPECT_GT(not_simple, 1000);
}

TEST(Validate, LargeStarPolygonIsSimple) {
  Ring star;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = i % 2 == 0 ? 1.0 : 0.5;
    star.push_back({r * std::cos(t), r * std::sin(t)});
  }
  auto r = ValidatePolygon(Poly(star));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r.value().outer.size(), static_cast<size_t>(n));
}

// The O(n) path (issue 14): a lone ring that turns strictly one way and goes
// round once is simple without the sweep. Rings that turn one way but wind
// two or three times (pentagrams, heptagrams) must still be refused, and
// every ring the test makes is judged against the all-pairs definition.
TEST(Validate, StrictlyConvexRingsSkipTheSweepAndMultiWoundOnesAreCaught) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int fast = 0, wound = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 12);
    const int winds = 1 + static_cast<int>(rng() % 3);  // times round the centre
    // Angles increasing by less than pi: strictly convex when it winds once
    // (points on a circle), a star polygon {n/winds} when more.
    Ring ring;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * winds * (i + 0.3 * u(rng)) / n;
      ring.push_back({std::cos(t) * 10, std::sin(t) * 10});
    }
    if (trial % 2) std::reverse(ring.begin(), ring.end());
    bool strict_turns = true;
    int turn = 0;
    for (int i = 0; i < n; ++i) {
      const int o = Orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
      if (o == 0 || (turn != 0 && o != turn)) strict_turns = false;
      turn = o;
    }
    const bool simple = BruteForceSimple(ring);
    EXPECT_EQ(IsStrictlyConvexSimple(ring), strict_turns && simple) << "trial " << trial;
    auto r = ValidatePolygon(Poly(ring));
    if (!r.ok() && r.error().status == Status::kZeroArea) continue;
    ASSERT_EQ(r.ok(), simple) << "trial " << trial << " winds " << winds;
    if (r.ok()) {
      EXPECT_EQ(RingOrientation(r.value().outer), 1);
    }
    fast += IsStrictlyConvexSimple(ring);
    wound += strict_turns && !simple;
  }
  EXPECT_GT(fast, 500);
  EXPECT_GT(wound, 300);
  // Collinear vertices and a reflex one take the sweep, and are judged by it.
  EXPECT_FALSE(IsStrictlyConvexSimple({{0, 0}, {2, 0}, {4, 0}, {4, 4}}));
  EXPECT_TRUE(ValidatePolygon(Poly({{0, 0}, {2, 0}, {4, 0}, {4, 4}})).ok());
  EXPECT_FALSE(IsStrictlyConvexSimple({{0, 0}, {4, 0}, {1, 1}, {0, 4}}));
  EXPECT_TRUE(IsStrictlyConvexSimple(kSquare));
}

TEST(IsConvex, DetectsReflexVertex) {
  EXPECT_TRUE(IsConvex(kSquare));
  EXPECT_TRUE(IsConvex({{0, 0}, {2, 0}, {4, 0}, {4, 4}}));
  EXPECT_FALSE(IsConvex({{0, 0}, {4, 0}, {1, 1}, {0, 4}}));
}

}  // namespace
}  // namespace cspace::geometry

namespace cspace::geometry {
namespace {

// 40 000 holes: nesting checks must not be quadratic.
TEST(Validate, ManyHolesInLinearishTime) {
  PolygonWithHoles p{{{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}, {}};
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 200; ++j) {
      const double x = 5.0 * i + 1, y = 5.0 * j + 1;
      p.holes.push_back({{x, y}, {x + 1, y}, {x + 1, y + 1}});
    }
  }
  auto ok = ValidatePolygon(p);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok.value().holes.size(), 40000u);
  // One more hole around hole 777 nests it.
  const Ring& h = p.holes[777];
  p.holes.push_back({{h[0].x - 0.5, h[0].y - 0.5},
                     {h[0].x + 2, h[0].y - 0.5},
                     {h[0].x + 2, h[0].y + 2},
                     {h[0].x - 0.5, h[0].y + 2}});
  auto nested = ValidatePolygon(p);
  ASSERT_FALSE(nested.ok());
  EXPECT_EQ(nested.error().status, Status::kHolesIntersect);
  EXPECT_EQ(nested.error().locations[0].ring, 777);
}

}  // namespace
}  // namespace cspace::geometry

namespace cspace::geometry {
namespace {

// A 100 000-vertex outer ring with 20 000 holes: the holes-inside test must
// not be holes x outer vertices.
TEST(Validate, BigOuterRingWithManyHoles) {
  PolygonWithHoles p;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    p.outer.push_back({1000 * std::cos(t), 1000 * std::sin(t)});
  }
  for (int i = 0; i < 141; ++i) {
    for (int j = 0; j < 141; ++j) {
      const double x = -600 + 8.5 * i, y = -600 + 8.5 * j;
      p.holes.push_back({{x, y}, {x + 1, y}, {x + 1, y + 1}});
    }
  }
  auto ok = ValidatePolygon(p);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  p.holes.push_back({{990, 0}, {995, 0}, {1500, 1}});  // pokes out of the disk
  EXPECT_EQ(StatusOf(p), Status::kHoleNotInside);
  p.holes.back() = {{1200, 0}, {1201, 0}, {1200, 1}};  // wholly outside
  EXPECT_EQ(StatusOf(p), Status::kHoleNotInside);
}

}  // namespace
}  // namespace cspace::geometry
