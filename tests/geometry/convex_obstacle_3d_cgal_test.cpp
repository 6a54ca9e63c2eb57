// ConvexObstacle3's exact box and segment tests against CGAL's do_intersect of
// the boundary triangles (an independent exact oracle), on random polytopes
// with random boxes and segments, and on touching contacts built exactly.

#include "cspace/geometry/convex_obstacle_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cgal_oracle_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "random_polytopes.h"

namespace cspace::geometry {
namespace {

TEST(ConvexObstacle3Cgal, RandomBoxesAndSegments) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-2.0, 2.0), s(0.01, 1.0);
  int meets = 0, misses = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto hull = ConvexHull3(testing::EllipsoidPoints(rng, 4 + trial, 1.0, 0.6, 1.3, {}));
    ASSERT_TRUE(hull.ok());
    const Polytope3& p = hull.value();
    const ConvexObstacle3 obstacle(p);
    for (int k = 0; k < 200; ++k) {
      const Point3 lo{u(rng), u(rng), u(rng)};
      const Point3 hi{lo.x + s(rng), lo.y + s(rng), lo.z + s(rng)};
      const bool expected = testing::CgalPolytopeMeetsBox(p, lo, hi);
      ASSERT_EQ(obstacle.MeetsBox({lo, hi}), expected) << "trial " << trial << " box " << k;
      (expected ? meets : misses)++;
      const Point3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
      ASSERT_EQ(obstacle.MeetsSegment(a, b), testing::CgalPolytopeMeetsSegment(p, a, b))
          << "trial " << trial << " segment " << k;
    }
  }
  EXPECT_GT(meets, 500);
  EXPECT_GT(misses, 500);
}

// Exact contacts: a unit cube and an octahedron touched by boxes and segments
// at a face, an edge and a vertex, and missed by one ulp.
TEST(ConvexObstacle3Cgal, TouchingContactsAreExact) {
  const Polytope3 cube = ConvexHull3(testing::BoxPoints({0, 0, 0}, {1, 1, 1})).value();
  const Polytope3 octa = ConvexHull3(testing::OctahedronPoints(1)).value();
  const double up = std::nextafter(1.0, 2.0);
  struct BoxCase {
    Point3 lo, hi;
  };
  for (const Polytope3* p : {&cube, &octa}) {
    const ConvexObstacle3 o(*p);
    for (const BoxCase& c :
         {BoxCase{{1, 0.2, 0.2}, {2, 0.5, 0.5}}, BoxCase{{1, 1, 0.2}, {2, 2, 0.5}},
          BoxCase{{1, 1, 1}, {2, 2, 2}}, BoxCase{{up, 0, 0}, {2, 1, 1}},
          BoxCase{{0.5, 0.5, 0.5}, {2, 2, 2}}, BoxCase{{-3, -3, -3}, {3, 3, 3}},
          BoxCase{{0.5, 0.5, -1}, {1, 1, 0}}, BoxCase{{0.5, 0.5, -1}, {1, 1, -0.0001}}}) {
      EXPECT_EQ(o.MeetsBox({c.lo, c.hi}), testing::CgalPolytopeMeetsBox(*p, c.lo, c.hi));
    }
    const Point3 segs[][2] = {{{2, 0, 0}, {0, 2, 0}},      {{2, 0, 0}, {0, 2, 0.0001}},
                              {{1, -1, 0.5}, {1, 2, 0.5}}, {{up, -1, 0.5}, {up, 2, 0.5}},
                              {{-1, -1, -1}, {2, 2, 2}},   {{0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}},
                              {{1, 1, 1}, {1, 1, 1}},      {{0.5, 0.5, 2}, {0.5, 0.5, 1}}};
    for (const auto& sg : segs) {
      EXPECT_EQ(o.MeetsSegment(sg[0], sg[1]), testing::CgalPolytopeMeetsSegment(*p, sg[0], sg[1]))
          << (p == &cube ? "cube" : "octahedron") << " segment " << (&sg - segs);
    }
  }
  const ConvexObstacle3 c(cube);
  EXPECT_TRUE(c.MeetsBox({{1, 1, 1}, {2, 2, 2}}));         // a shared corner
  EXPECT_FALSE(c.MeetsBox({{up, 0, 0}, {2, 1, 1}}));       // one ulp away
  EXPECT_TRUE(c.MeetsSegment({1, -1, 0.5}, {1, 2, 0.5}));  // along a face
  EXPECT_TRUE(c.Contains({1, 1, 1}));
  EXPECT_FALSE(c.Contains({up, 1, 1}));
}

}  // namespace
}  // namespace cspace::geometry
