// Point queries against a C-space: inside and distance, against brute force.
#include "cspace/planner/point_query_2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "clearance_oracle.h"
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

}  // namespace
}  // namespace cspace::planner
