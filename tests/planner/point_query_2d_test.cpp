// Point queries against a C-space: inside and distance, against brute force.
#include "cspace/planner/point_query_2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "clearance_oracle.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "random_polygons.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

TEST(ClearanceIndex2d, MatchesBruteForce) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> c(-20, 20);
    std::vector<geometry::PolygonWithHoles> parts;
    for (int i = 0; i < 25; ++i) {
      parts.push_back(testing::RandomStar(rng, 12, 3.0, 0.4, {c(rng), c(rng)}, 0.3));
    }
    parts.push_back(testing::Rectangle(-5, -5, 5, 5));
    const auto set = geometry::UnionPolygons(parts);
    ASSERT_TRUE(set.ok());
    const ClearanceIndex2d index(set.value());
    std::vector<Point2> points;
    for (int i = 0; i < 3000; ++i) points.push_back({c(rng) * 1.2, c(rng) * 1.2});
    // Points exactly on the boundary: vertices and edge midpoints of integers.
    points.push_back({-5, -5});
    points.push_back({5, 5});
    std::vector<char> inside;
    std::vector<double> distance;
    index.Query(points, inside, distance, seed % 2 ? 1 : 2);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point2 p = points[i];
      const testing::Clearance expected = testing::BruteForceClearance(set.value(), p);
      const bool in = expected.inside;
      const double d = expected.distance;
      ASSERT_EQ(bool(inside[i]), in) << "seed " << seed << " point " << p.x << " " << p.y;
      ASSERT_NEAR(distance[i], d, 1e-12 * (1 + d)) << "seed " << seed << " point " << i;
    }
  }
}

// The C-obstacles of a disk robot as lines and exact arcs (CurvedObstacles).
std::vector<geometry::CurvedPolygon2> Arcs(const std::vector<geometry::RoundedShape2>& obstacles,
                                           double robot_radius) {
  const auto cspace = geometry::BuildCurvedCspace2(
      obstacles, geometry::MakeDisk({0, 0}, robot_radius), {0, 0}, 1e-6);
  EXPECT_TRUE(cspace.ok());
  if (!cspace.ok()) return {};
  const geometry::OffsetPieces pieces = geometry::CurvedObstacles(cspace.value());
  EXPECT_EQ(pieces.line_rings, 0u);
  EXPECT_LT(pieces.bound, 1e-12);
  return pieces.polygons;
}

// A square and a disk, for a disk robot of radius 0.5: the square grown by
// 0.5 and the disk of radius 1.5. Their signed distances in closed form
// (the square convex: inside, r plus the depth) are the oracle, at random
// points and at points 1e-9 either side of the exact boundary, far inside
// the polygons' tolerance of 1e-6.
TEST(ClearanceIndex2d, ArcsAnswerTheExactOffset) {
  const auto pieces = Arcs({geometry::MakeRoundedPolygon(testing::Rectangle(0, 0, 2, 2), 0),
                            geometry::MakeDisk({6, 1}, 1)},
                           0.5);
  ASSERT_EQ(pieces.size(), 2u);
  const ClearanceIndex2d index(pieces);
  auto signed_distance = [](Point2 p) {
    const double dx = std::max({0.0, -p.x, p.x - 2}), dy = std::max({0.0, -p.y, p.y - 2});
    const double out = std::hypot(dx, dy);
    const double depth = std::min({p.x, 2 - p.x, p.y, 2 - p.y});
    const double square = out > 0 ? out - 0.5 : -(0.5 + depth);
    const double disk = std::hypot(p.x - 6, p.y - 1) - 1.5;
    return std::fabs(square) < std::fabs(disk) || square < 0 ? square : disk;
  };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-2, 9), y(-2, 4), turn(0, 2 * std::numbers::pi);
  std::vector<Point2> points;
  for (int i = 0; i < 4000; ++i) points.push_back({x(rng), y(rng)});
  for (int i = 0; i < 400; ++i) {
    const double a = turn(rng), side = i % 2 ? 1e-9 : -1e-9;
    points.push_back({6 + (1.5 + side) * std::cos(a), 1 + (1.5 + side) * std::sin(a)});
    // About the square's corner (2, 2), on its quarter of the arc.
    const double q = std::numbers::pi / 2 * (i % 97) / 97.0;
    points.push_back({2 + (0.5 + side) * std::cos(q), 2 + (0.5 + side) * std::sin(q)});
  }
  std::vector<char> inside;
  std::vector<double> distance;
  index.Query(points, inside, distance, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double s = signed_distance(points[i]);
    ASSERT_EQ(bool(inside[i]), s <= 0) << i << " at " << points[i].x << " " << points[i].y;
    ASSERT_NEAR(distance[i], std::fabs(s), 1e-11) << i;
  }
}

// Two overlapping disks for a disk robot: one ring of two arcs meeting at
// reflex joints. Oracle: the nearest point of each circle when it lies
// outside the other disk, and the two crossings.
TEST(ClearanceIndex2d, ArcsMeetingAtReflexJoints) {
  const Point2 c[2] = {{0, 0}, {1.6, 0.4}};
  const double r = 1.25;  // 1 + the robot's 0.25
  const auto pieces = Arcs({geometry::MakeDisk(c[0], 1), geometry::MakeDisk(c[1], 1)}, 0.25);
  ASSERT_EQ(pieces.size(), 1u);
  const ClearanceIndex2d index(pieces);
  // The crossings of the two circles.
  const double d = std::hypot(c[1].x - c[0].x, c[1].y - c[0].y);
  const double along = d / 2, half = std::sqrt(r * r - along * along);
  const Point2 mid{(c[0].x + c[1].x) / 2, (c[0].y + c[1].y) / 2};
  const Point2 n{-(c[1].y - c[0].y) / d, (c[1].x - c[0].x) / d};
  const Point2 joints[2] = {{mid.x + half * n.x, mid.y + half * n.y},
                            {mid.x - half * n.x, mid.y - half * n.y}};
  auto oracle = [&](Point2 p, bool* in) {
    double best = INFINITY;
    *in = false;
    for (int i = 0; i < 2; ++i) {
      const double from = std::hypot(p.x - c[i].x, p.y - c[i].y);
      *in = *in || from <= r;
      const Point2 q{c[i].x + r * (p.x - c[i].x) / from, c[i].y + r * (p.y - c[i].y) / from};
      if (std::hypot(q.x - c[1 - i].x, q.y - c[1 - i].y) >= r) {
        best = std::min(best, std::fabs(from - r));
      }
    }
    for (const Point2& j : joints) best = std::min(best, std::hypot(p.x - j.x, p.y - j.y));
    return best;
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-2, 4), y(-2, 2.5);
  std::vector<Point2> points;
  for (int i = 0; i < 4000; ++i) points.push_back({x(rng), y(rng)});
  for (int i = -20; i <= 20; ++i) {  // along the line through the joints
    points.push_back({mid.x + 0.1 * i * n.x, mid.y + 0.1 * i * n.y});
  }
  std::vector<char> inside;
  std::vector<double> distance;
  index.Query(points, inside, distance, 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool in = false;
    const double expected = oracle(points[i], &in);
    if (expected < 1e-9) continue;  // on the boundary to rounding
    ASSERT_EQ(bool(inside[i]), in) << i << " at " << points[i].x << " " << points[i].y;
    ASSERT_NEAR(distance[i], expected, 1e-11) << i;
  }
}

}  // namespace
}  // namespace cspace::planner
