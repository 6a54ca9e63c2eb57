// The C-space objects (cspace_2d.h, cspace_3d.h) through their own headers:
// analytic answers, input numbering of errors, the union of overlapping sums.
#include <gtest/gtest.h>

#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/cspace_3d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/polytope_3d.h"
#include "random_polygons.h"
#include "random_polytopes.h"

namespace cspace::geometry {
namespace {

using testing::Rectangle;

TEST(Cspace2, BoxAmongBoxesIsTheDilatedBoxes) {
  // Two unit boxes 3 apart, a robot of side 1 about its centre: two boxes of
  // side 2, disjoint, area 8.
  const auto cspace = BuildCspace2({Rectangle(0, 0, 1, 1), Rectangle(4, 0, 5, 1)},
                                   Rectangle(-0.5, -0.5, 0.5, 0.5), {0, 0});
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  EXPECT_EQ(cspace.value().obstacles.size(), 2u);
  EXPECT_EQ(cspace.value().obstacle_count, 2u);
  EXPECT_DOUBLE_EQ(Area(cspace.value().obstacles), 8.0);
  EXPECT_GT(cspace.value().totals.convolution_segments, 0u);
}

TEST(Cspace2, OverlappingSumsAreUnited) {
  // Boxes 0.5 apart: their dilations by 1 overlap into one 2 x 4.5 region.
  const auto cspace = BuildCspace2({Rectangle(0, 0, 1, 1), Rectangle(1.5, 0, 2.5, 1)},
                                   Rectangle(-0.5, -0.5, 0.5, 0.5), {0, 0});
  ASSERT_TRUE(cspace.ok());
  ASSERT_EQ(cspace.value().obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(Area(cspace.value().obstacles), 3.5 * 2.0);
}

TEST(Cspace2, TheReferenceShiftsTheCspace) {
  // Reference at the robot's corner (0, 0) of a robot [0,1]^2: the
  // C-obstacle of [2,3]^2 is [1,3]^2.
  const auto cspace = BuildCspace2({Rectangle(2, 2, 3, 3)}, Rectangle(0, 0, 1, 1), {0, 0});
  ASSERT_TRUE(cspace.ok());
  double lo_x = 1e9, hi_x = -1e9;
  for (const Point2& p : cspace.value().obstacles.at(0).outer) {
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
  }
  EXPECT_EQ(lo_x, 1.0);
  EXPECT_EQ(hi_x, 3.0);
}

TEST(Cspace2, ErrorsNameTheirInput) {
  const PolygonWithHoles bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}};
  const PolygonWithHoles box = Rectangle(0, 0, 1, 1);
  const auto bad_obstacle = BuildCspace2({box, bowtie}, box, {0, 0});
  ASSERT_FALSE(bad_obstacle.ok());
  EXPECT_EQ(bad_obstacle.error().status, Status::kSelfIntersection);
  EXPECT_EQ(bad_obstacle.error().locations.at(0).input, 1);

  const auto bad_robot = BuildCspace2({box, box}, bowtie, {0, 0});
  ASSERT_FALSE(bad_robot.ok());
  EXPECT_EQ(bad_robot.error().locations.at(0).input, RobotInput(2));

  const auto far = BuildCspace2({box, box}, box, {1e16, 0});
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().status, Status::kPrecisionExceeded);
  EXPECT_EQ(far.error().locations.at(0).input, ReferenceInput(2));

  const auto far_obstacle = BuildCspace2({box, Rectangle(1e16, 0, 1e16 + 4, 4)}, box, {0, 0});
  ASSERT_FALSE(far_obstacle.ok());
  EXPECT_EQ(far_obstacle.error().status, Status::kPrecisionExceeded);
  EXPECT_EQ(far_obstacle.error().locations.at(0).input, 1);
}

TEST(Cspace2, NoObstaclesIsAnEmptyCspace) {
  const auto cspace = BuildCspace2({}, Rectangle(0, 0, 1, 1), {0, 0});
  ASSERT_TRUE(cspace.ok());
  EXPECT_TRUE(cspace.value().obstacles.empty());
}

Polytope3 Cube(double lo, double hi) {
  return ConvexHull3(testing::BoxPoints({lo, lo, lo}, {hi, hi, hi})).value();
}

TEST(Cspace3, CubeAmongCubesIsTheDilatedCubes) {
  // Unit cubes, a robot cube of side 0.5 about the reference [1, 1, 1]
  // (its centre): each C-obstacle is a cube of side 1.5, volume 3.375,
  // translated by the reference.
  const Polytope3 robot =
      ConvexHull3(testing::BoxPoints({0.75, 0.75, 0.75}, {1.25, 1.25, 1.25})).value();
  const auto cspace = BuildCspace3({{Cube(0, 1)}, {Cube(3, 4)}}, {robot}, {1, 1, 1});
  ASSERT_TRUE(cspace.ok()) << cspace.error().message;
  ASSERT_EQ(cspace.value().obstacles.size(), 2u);
  EXPECT_EQ(cspace.value().source, (std::vector<int>{0, 1}));
  for (const double v : cspace.value().volumes) EXPECT_NEAR(v, 3.375, 1e-12);
  double lo = 1e9, hi = -1e9;
  for (const Point3& p : cspace.value().obstacles[0].vertices) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  EXPECT_EQ(lo, -0.25);
  EXPECT_EQ(hi, 1.25);
}

TEST(Cspace3, PartsPairUpAndShareTheBudget) {
  const auto sums = SumConvexParts3({Cube(0, 1), Cube(2, 3)}, {Cube(0, 1), Cube(5, 6)});
  ASSERT_TRUE(sums.ok());
  EXPECT_EQ(sums.value().sums.size(), 4u);
  EXPECT_EQ(sums.value().totals.overlay_edges, 4u * 12u);
  Minkowski3Options tight;
  tight.max_overlay_edges = 3 * 12;  // three cube sums, not four
  const auto refused = SumConvexParts3({Cube(0, 1), Cube(2, 3)}, {Cube(0, 1), Cube(5, 6)}, tight);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().status, Status::kLimitExceeded);
}

TEST(Cspace3, FarReferenceIsRefusedNamingIt) {
  const auto cspace = BuildCspace3({{Cube(0, 1)}}, {Cube(0, 0.5)}, {0, 0, 1e16});
  ASSERT_FALSE(cspace.ok());
  EXPECT_EQ(cspace.error().status, Status::kPrecisionExceeded);
  EXPECT_EQ(cspace.error().locations.at(0).input, 2);
}

}  // namespace
}  // namespace cspace::geometry
