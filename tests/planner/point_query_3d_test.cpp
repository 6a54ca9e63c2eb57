// 3D point queries against boxes, where the distance has a closed form.
#include "cspace/planner/point_query_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cspace/geometry/polytope_3d.h"
#include "random_polytopes.h"

namespace cspace::planner {
namespace {

using geometry::Point3;

TEST(ClearanceIndex3d, BoxesHaveClosedFormDistances) {
  struct B {
    Point3 lo, hi;
  };
  const std::vector<B> boxes = {
      {{0, 0, 0}, {2, 2, 2}}, {{5, -1, 0}, {6, 4, 1}}, {{-4, -4, -4}, {-3, 0, 4}}};
  std::vector<geometry::Polytope3> polytopes;
  for (const B& b : boxes)
    polytopes.push_back(geometry::ConvexHull3(testing::BoxPoints(b.lo, b.hi)).value());
  const ClearanceIndex3d index(polytopes);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-6, 8);
  std::vector<Point3> points;
  for (int i = 0; i < 5000; ++i) points.push_back({u(rng), u(rng), u(rng)});
  points.push_back({2, 1, 1});  // on a face: inside, depth 0
  points.push_back({1, 1, 1});  // centre: depth 1
  std::vector<char> inside;
  std::vector<double> distance;
  index.Query(points, inside, distance, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point3 p = points[i];
    bool in = false;
    double out = INFINITY, depth = 0;
    for (const B& b : boxes) {
      const double dx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x});
      const double dy = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
      const double dz = std::max({b.lo.z - p.z, 0.0, p.z - b.hi.z});
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (d == 0) {
        in = true;
        depth = std::max(depth, std::min({p.x - b.lo.x, b.hi.x - p.x, p.y - b.lo.y, b.hi.y - p.y,
                                          p.z - b.lo.z, b.hi.z - p.z}));
      }
      out = std::min(out, d);
    }
    ASSERT_EQ(bool(inside[i]), in) << i;
    ASSERT_NEAR(distance[i], in ? depth : out, 1e-12) << i;
  }
  EXPECT_TRUE(inside[points.size() - 2]);
  EXPECT_EQ(distance[points.size() - 2], 0.0);
  EXPECT_NEAR(distance[points.size() - 1], 1.0, 1e-15);
}

}  // namespace
}  // namespace cspace::planner
