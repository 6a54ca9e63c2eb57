#include "cspace/planner/plan_se2.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cspace/geometry/cspace_se2.h"
#include "cspace/planner/plan.h"
#include "random_polygons.h"

namespace cspace::planner {
namespace {

using geometry::Point2;
using geometry::RoundedShape2;
using testing::Rectangle;

constexpr double kPi = std::numbers::pi;

// An L-shaped corridor one unit wide: along y in [0, 1] from x = 0 to 10,
// then up x in [9, 10] to y = 10; walls fill the rest of [-1, 11]^2.
std::vector<RoundedShape2> LCorridor() {
  std::vector<RoundedShape2> walls;
  for (const auto& r : {Rectangle(-1, -1, 11, 0), Rectangle(-1, 1, 9, 11), Rectangle(10, 0, 11, 11),
                        Rectangle(-1, 0, 0, 1), Rectangle(9, 10, 10, 11)}) {
    walls.push_back(geometry::MakeRoundedPolygon(r, 0.0));
  }
  return walls;
}

// A rod `length` long and 0.1 wide, its reference point at its centre.
RoundedShape2 Rod(double length) {
  return geometry::MakeRoundedPolygon(Rectangle(-length / 2, -0.05, length / 2, 0.05), 0.0);
}

struct Se2Setup {
  geometry::CspaceSe2 layers;
  geometry::Cspace2 at_start, at_goal;
};

Se2Plan PlanThrough(const std::vector<RoundedShape2>& obstacles, const RoundedShape2& robot,
                    Pose2 start, Pose2 goal, std::size_t headings, const GridFrame& frame,
                    Search search = Search::kAStar) {
  const double tolerance = 1e-4;
  auto layers = geometry::BuildCspaceSe2(obstacles, robot, {0, 0}, headings, tolerance, {}, 2);
  EXPECT_TRUE(layers.ok()) << layers.error().message;
  auto s = geometry::CspaceAtHeading(obstacles, robot, {0, 0}, start.theta, tolerance);
  auto g = geometry::CspaceAtHeading(obstacles, robot, {0, 0}, goal.theta, tolerance);
  EXPECT_TRUE(s.ok() && g.ok());
  std::vector<geometry::PolygonSet> sets;
  for (auto& layer : layers.value().layers) sets.push_back(std::move(layer.obstacles));
  const LayeredGrid2 space(std::move(sets), frame, 2);
  const FreeSpace2d start_space(s.value().obstacles), goal_space(g.value().obstacles);
  Se2Query q{start, goal, search, layers.value().reach};
  return PlanSe2(space, start_space, goal_space, q);
}

const GridFrame kCorridorFrame{{-1, -1}, 0.1, 120, 120};

TEST(PlanSe2, ALongRodTurnsThroughTheCorridorCorner) {
  for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
    const Se2Plan plan = PlanThrough(LCorridor(), Rod(1.6), {{1.5, 0.5}, 0.0},
                                     {{9.5, 8.0}, kPi / 2}, 36, kCorridorFrame, search);
    ASSERT_EQ(plan.status, PlanStatus::kFound) << SearchName(search);
    EXPECT_EQ(plan.path.front(), (Pose2{{1.5, 0.5}, 0.0}));
    EXPECT_EQ(plan.path.back(), (Pose2{{9.5, 8.0}, kPi / 2}));
    // It must turn a quarter turn at least, and travel at least the corridor.
    EXPECT_GE(plan.turning, kPi / 2 - 1e-9);
    EXPECT_GE(plan.length, (9.5 - 1.5) + (8.0 - 0.5) - 2 * std::sqrt(2.0));
    // Turns cost the reach per radian: the rod's half-diagonal.
    EXPECT_NEAR(plan.cost, plan.length + std::hypot(0.8, 0.05) * plan.turning, 1e-9 * plan.cost);
    for (std::size_t k = 1; k < plan.path.size(); ++k) {
      const Pose2 &a = plan.path[k - 1], &b = plan.path[k];
      EXPECT_TRUE(a.p == b.p || a.theta == b.theta) << "motion " << k << " both moves and turns";
    }
  }
}

TEST(PlanSe2, ARodTooLongForAnyTurnAtTheCornerHasNoPath) {
  // A segment turning a corner between corridors of widths a and b passes
  // only if its length is below (a^(2/3) + b^(2/3))^(3/2) = 2^1.5 for 1 and 1.
  const Se2Plan plan = PlanThrough(LCorridor(), Rod(3.0), {{2.0, 0.5}, 0.0}, {{9.5, 8.0}, kPi / 2},
                                   36, kCorridorFrame);
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_TRUE(plan.path.empty());
  EXPECT_GT(plan.expanded, 0u);
}

TEST(PlanSe2, EndpointsInCollisionOrOffTheFrame) {
  // Vertical, the 2-long rod crosses the corridor's walls at x = 1.5.
  EXPECT_EQ(PlanThrough(LCorridor(), Rod(2.0), {{1.5, 0.5}, kPi / 2}, {{9.5, 8}, kPi / 2}, 16,
                        kCorridorFrame)
                .status,
            PlanStatus::kStartInCollision);
  EXPECT_EQ(
      PlanThrough(LCorridor(), Rod(2.0), {{1.5, 0.5}, 0.0}, {{9.5, 8}, 0.0}, 16, kCorridorFrame)
          .status,
      PlanStatus::kGoalInCollision);
  EXPECT_EQ(
      PlanThrough(LCorridor(), Rod(2.0), {{1.5, 0.5}, 0.0}, {{12, 8}, 0.0}, 16, kCorridorFrame)
          .status,
      PlanStatus::kOutOfBounds);
}

TEST(PlanSe2, ADiskRobotSeesTheTranslationalCspaceInEveryLayer) {
  std::mt19937_64 rng(12);
  std::vector<RoundedShape2> obstacles;
  for (int i = 0; i < 6; ++i) {
    std::uniform_real_distribution<double> u(1.0, 9.0);
    obstacles.push_back(geometry::MakeRoundedPolygon(
        testing::RandomConvexPolygon(rng, 7, 0.8, 0.5, {u(rng), u(rng)}), 0.0));
  }
  const RoundedShape2 disk = geometry::MakeDisk({0, 0}, 0.3);
  const double tolerance = 1e-4;
  auto translational = geometry::BuildCurvedCspace2(obstacles, disk, {0, 0}, tolerance);
  auto layers = geometry::BuildCspaceSe2(obstacles, disk, {0, 0}, 12, tolerance);
  ASSERT_TRUE(translational.ok() && layers.ok());
  EXPECT_EQ(layers.value().sweep_radius, 0.0);
  for (const geometry::Cspace2& layer : layers.value().layers)
    EXPECT_EQ(layer.obstacles, translational.value().obstacles);

  // The same path length as the translational A* (turns are free: no reach).
  const GridFrame frame{{0, 0}, 0.1, 100, 100};
  const Point2 s{0.5, 0.5}, g{9.5, 9.2};
  const OccupancyGrid grid = RasterizeConservative(translational.value().obstacles, frame);
  PlanQuery<Point2> q{s, g, Search::kAStar};
  q.refine = false;
  const PathPlan flat = Plan(PolygonGrid2{translational.value().obstacles, grid, frame}, q);
  ASSERT_EQ(flat.status, PlanStatus::kFound);
  const Se2Plan turned = PlanThrough(obstacles, disk, {s, 1.0}, {g, 4.0}, 12, frame);
  ASSERT_EQ(turned.status, PlanStatus::kFound);
  EXPECT_NEAR(turned.length, flat.length, 1e-9 * flat.length);
  EXPECT_EQ(turned.cost, turned.length);
}

TEST(CspaceSe2, LayerOfIsTheNearestHeadingModuloATurn) {
  EXPECT_EQ(geometry::LayerOf(0.0, 8), 0u);
  EXPECT_EQ(geometry::LayerOf(2 * kPi - 0.1, 8), 0u);
  EXPECT_EQ(geometry::LayerOf(-0.1, 8), 0u);
  EXPECT_EQ(geometry::LayerOf(kPi / 4 + 0.3, 8), 1u);
  EXPECT_EQ(geometry::LayerOf(-kPi / 2, 8), 6u);
  EXPECT_EQ(geometry::LayerOf(9 * kPi / 4, 8), 1u);
  for (std::size_t i = 0; i < 72; ++i)
    EXPECT_EQ(geometry::LayerOf(geometry::LayerHeading(i, 72), 72), i);
}

TEST(CspaceSe2, TurningByZeroOrAboutTheCoreIsExact) {
  const RoundedShape2 rod = Rod(2.0);
  const geometry::TurnedShape none = geometry::TurnAbout(rod, {3, 4}, 0.0);
  EXPECT_EQ(none.shape.polygon, rod.polygon);
  EXPECT_EQ(none.error, 0.0);
  const geometry::TurnedShape disk =
      geometry::TurnAbout(geometry::MakeDisk({3, 4}, 1), {3, 4}, 1.0);
  EXPECT_EQ(disk.shape.a, (Point2{3, 4}));
  EXPECT_EQ(disk.error, 0.0);
  const geometry::TurnedShape quarter = geometry::TurnAbout(rod, {0, 0}, kPi / 2);
  EXPECT_GT(quarter.error, 0.0);
  EXPECT_LT(quarter.error, 1e-12);
  EXPECT_NEAR(quarter.shape.polygon.outer[0].x, 0.05, 1e-15);
  EXPECT_NEAR(quarter.shape.polygon.outer[0].y, -1.0, 1e-15);
  EXPECT_NEAR(geometry::CoreReach(rod, {0, 0}), std::hypot(1.0, 0.05), 1e-12);
}

}  // namespace
}  // namespace cspace::planner
