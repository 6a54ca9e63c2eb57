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

// A 40 x 40 map: an L corridor 5 cells wide along the bottom (rows 1-5),
// then up the right (columns 34-38).
OccupancyGrid LMap() {
  OccupancyGrid map(40, 40);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      const bool free = (y >= 1 && y <= 5 && x >= 1 && x <= 38) || (x >= 34 && x <= 38 && y >= 1);
      map.SetBlocked(x, y, !free || y == 39);
    }
  }
  return map;
}

// Whether the rod (length x 0.6 cells about its reference at the cell
// centre) at the pose meets a blocked cell: 41 x 5 points of it, each in or
// on a blocked square (a point on a shared edge meets both).
bool RodHits(const OccupancyGrid& map, double length, double x, double y, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 4; ++j) {
      const double u = length * (i / 40.0 - 0.5), v = 0.6 * (j / 4.0 - 0.5);
      const double px = x + c * u - s * v, py = y + s * u + c * v;
      for (const double qx : {std::floor(px), std::ceil(px) - 1}) {
        for (const double qy : {std::floor(py), std::ceil(py) - 1}) {
          if (!map.Inside(int(qx), int(qy)) || map.Blocked(int(qx), int(qy))) return true;
        }
      }
    }
  }
  return false;
}

TEST(PlanSe2Grid, ARodTurnsTheMapsCornerAndEveryMotionIsFreeWhereSampled) {
  const OccupancyGrid map = LMap();
  for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
    const double length = 5.0;
    const RoundedShape2 rod =
        geometry::MakeRoundedPolygon(Rectangle(-length / 2, -0.3, length / 2, 0.3), 0.0);
    auto layers = BuildFootprintLayers(map, rod, 72, 1e-3, 1u << 24, 2);
    ASSERT_TRUE(layers.ok()) << layers.error().message;
    EXPECT_NEAR(layers.value().growth, layers.value().sweep_radius + std::sqrt(0.5), 1e-12);
    GridSe2Query q{{{8, 3}, 0.0}, {{36, 30}, kPi / 2}, search, layers.value().reach};
    auto plan = PlanSe2(map, rod, layers.value(), 1e-3, q);
    ASSERT_TRUE(plan.ok());
    ASSERT_EQ(plan.value().status, PlanStatus::kFound) << SearchName(search);
    const auto& path = plan.value().path;
    EXPECT_EQ(path.front(), q.start);
    EXPECT_EQ(path.back(), q.goal);
    EXPECT_GE(plan.value().turning, kPi / 2 - 1e-9);
    for (std::size_t k = 1; k < path.size(); ++k) {
      const GridPose &a = path[k - 1], &b = path[k];
      const double turn = std::remainder(b.theta - a.theta, 2 * kPi);
      ASSERT_TRUE(a.cell == b.cell || a.theta == b.theta) << "motion " << k;
      for (int i = 0; i <= 50; ++i) {
        const double t = i / 50.0;
        const double x = a.cell.x + 0.5 + t * (b.cell.x - a.cell.x);
        const double y = a.cell.y + 0.5 + t * (b.cell.y - a.cell.y);
        ASSERT_FALSE(RodHits(map, length, x, y, a.theta + t * turn))
            << SearchName(search) << " motion " << k << " at " << t;
      }
    }
  }
}

TEST(PlanSe2Grid, ARodTooLongForTheCornerHasNoPathAndEndpointsAreExact) {
  const OccupancyGrid map = LMap();
  auto rod = [](double length) {
    return geometry::MakeRoundedPolygon(Rectangle(-length / 2, -0.3, length / 2, 0.3), 0.0);
  };
  auto plan = [&](double length, GridPose start, GridPose goal) {
    auto layers = BuildFootprintLayers(map, rod(length), 72, 1e-3, 1u << 24, 2);
    EXPECT_TRUE(layers.ok());
    return PlanSe2(map, rod(length), layers.value(), 1e-3,
                   {start, goal, Search::kAStar, layers.value().reach})
        .value();
  };
  const GridSe2Plan long_rod = plan(7.0, {{10, 3}, 0.0}, {{36, 30}, kPi / 2});
  EXPECT_EQ(long_rod.status, PlanStatus::kNoPath);
  EXPECT_GT(long_rod.expanded, 0u);
  // Upright in the 5-row corridor, a rod of 7 meets the walls; one of 4 fits.
  EXPECT_EQ(plan(7.0, {{10, 3}, kPi / 2}, {{36, 30}, kPi / 2}).status,
            PlanStatus::kStartInCollision);
  EXPECT_EQ(plan(5.0, {{10, 3}, 0.0}, {{36, 30}, 0.0}).status, PlanStatus::kGoalInCollision);
  EXPECT_EQ(plan(4.0, {{10, 3}, 0.0}, {{40, 30}, 0.0}).status, PlanStatus::kOutOfBounds);
  EXPECT_FALSE(RodHits(map, 4.0, 10.5, 3.5, kPi / 2));
  EXPECT_TRUE(RodHits(map, 7.0, 10.5, 3.5, kPi / 2));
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
