// 3D voxel planning: exact conservative voxelization, 26-connected A*,
// Lazy Theta* with exact line of sight, statuses.
#include "cspace/planner/voxel_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cspace/geometry/polytope_3d.h"
#include "cspace/planner/plan.h"
#include "random_polytopes.h"

namespace cspace::planner {
namespace {

using geometry::ConvexObstacle3;
using geometry::Point3;

ConvexObstacle3 Box(Point3 lo, Point3 hi) {
  return ConvexObstacle3(geometry::ConvexHull3(testing::BoxPoints(lo, hi)).value());
}

VoxelGrid Voxelize(const std::vector<ConvexObstacle3>& obstacles, const VoxelFrame& f) {
  auto grid = VoxelizeConservative(obstacles, f, {});
  EXPECT_TRUE(grid.ok());
  return grid.ok() ? std::move(grid).value() : VoxelGrid{};
}

double Dist(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

TEST(Voxelize3d, EqualsTheBoxTestOnEveryVoxel) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> c(-3.0, 3.0);
  std::vector<ConvexObstacle3> obstacles;
  for (int i = 0; i < 6; ++i) {
    const auto hull = geometry::ConvexHull3(
        testing::EllipsoidPoints(rng, 12, 0.9, 0.5, 1.4, {c(rng), c(rng), c(rng)}));
    obstacles.emplace_back(hull.value());
  }
  obstacles.push_back(Box({-1, -1, -1}, {0.5, 0.25, 2}));  // faces exactly on voxel planes
  const VoxelFrame f{{-4, -4, -4}, 0.25, 32, 32, 32};
  const VoxelGrid grid = Voxelize(obstacles, f);
  int blocked = 0;
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i) {
        bool expected = false;
        for (const auto& o : obstacles) expected = expected || o.MeetsBox(f.Box(i, j, k));
        ASSERT_EQ(grid.Blocked(i, j, k), expected) << i << " " << j << " " << k;
        blocked += expected;
      }
    }
  }
  EXPECT_GT(blocked, 1000);
  // The box's closed faces lie on voxel planes: the voxels touching them are blocked.
  EXPECT_TRUE(grid.Blocked(18, 17, 16));   // x in [0.5, 0.75] touches the face x = 0.5
  EXPECT_FALSE(grid.Blocked(19, 17, 16));  // x in [0.75, 1]
}

TEST(VoxelAStar, OctileLengthsInFreeSpace) {
  const VoxelFrame f{{0, 0, 0}, 1.0, 10, 10, 10};
  const VoxelGrid grid = Voxelize({}, f);
  const PathPlan3 p =
      Plan(VoxelSpace3{{}, grid}, {f.Center(1, 1, 1), f.Center(4, 3, 2), Search::kAStar});
  ASSERT_EQ(p.status, PlanStatus::kFound);
  EXPECT_NEAR(p.length, std::sqrt(3.0) + std::sqrt(2.0) + 1.0, 1e-12);
  const PathPlan3 q =
      Plan(VoxelSpace3{{}, grid}, {{1.2, 1.3, 1.1}, {8.7, 6.1, 4.4}, Search::kAnyAngle});
  ASSERT_EQ(q.status, PlanStatus::kFound);
  EXPECT_NEAR(q.length, Dist({1.2, 1.3, 1.1}, {8.7, 6.1, 4.4}), 1e-12);
  EXPECT_EQ(q.path.size(), 2u);
}

// A wall x in [-0.5, 0.5] spanning the frame except above y = 2: the shortest
// path from (-5, 0, 0) to (5, 0, 0) bends over the wall's top edge. The
// voxel planes pass 0.03 above the edge, so the free voxel centres nearest it
// are 0.09 away (passages wide compared with the voxel).
TEST(VoxelPlanning, AroundAWallEdge) {
  const std::vector<ConvexObstacle3> wall = {Box({-0.5, -7, -3}, {0.5, 2, 3})};
  const VoxelFrame f{{-6, -5.97, -2}, 0.125, 96, 96, 32};
  const VoxelGrid grid = Voxelize(wall, f);
  const Point3 start{-5, 0, 0.1}, goal{5, 0, 0.1};
  const double exact = 2 * std::hypot(4.5, 2.0) + 1.0;
  const PathPlan3 a = Plan(VoxelSpace3{wall, grid}, {start, goal, Search::kAStar});
  ASSERT_EQ(a.status, PlanStatus::kFound);
  const PathPlan3 t = Plan(VoxelSpace3{wall, grid}, {start, goal, Search::kAnyAngle});
  ASSERT_EQ(t.status, PlanStatus::kFound);
  EXPECT_GE(t.length, exact - 1e-9);
  EXPECT_LE(t.length, exact * 1.01);
  EXPECT_GE(a.length, exact - 1e-9);
  // 26-connected paths are at most sqrt(1 + (sqrt2 - 1)^2 + (sqrt3 - sqrt2)^2) =
  // 1.1281 times the straight line, plus snapping and the conservative voxels.
  EXPECT_LE(a.length, exact * 1.1282 + 2 * std::sqrt(3.0) * f.voxel);
  for (const PathPlan3* p : {&a, &t}) {
    for (std::size_t k = 1; k < p->path.size(); ++k) {
      EXPECT_FALSE(SegmentHitsObstacles(p->path[k - 1], p->path[k], wall));
    }
  }
}

TEST(VoxelPlanning, Statuses) {
  // The goal enclosed by six slabs: no path.
  std::vector<ConvexObstacle3> shell = {Box({1, 1, 1}, {4, 4, 1.5}), Box({1, 1, 3.5}, {4, 4, 4}),
                                        Box({1, 1, 1}, {1.5, 4, 4}), Box({3.5, 1, 1}, {4, 4, 4}),
                                        Box({1, 1, 1}, {4, 1.5, 4}), Box({1, 3.5, 1}, {4, 4, 4})};
  const VoxelFrame f{{0, 0, 0}, 0.5, 12, 12, 12};
  const VoxelGrid grid = Voxelize(shell, f);
  EXPECT_EQ(
      Plan(VoxelSpace3{shell, grid}, {{0.2, 0.2, 0.2}, {2.5, 2.5, 2.5}, Search::kAStar}).status,
      PlanStatus::kNoPath);
  EXPECT_EQ(
      Plan(VoxelSpace3{shell, grid}, {{0.2, 0.2, 0.2}, {2.5, 2.5, 2.5}, Search::kAnyAngle}).status,
      PlanStatus::kNoPath);
  EXPECT_EQ(
      Plan(VoxelSpace3{shell, grid}, {{1.2, 1.2, 1.2}, {5.5, 5.5, 5.5}, Search::kAStar}).status,
      PlanStatus::kStartInCollision);
  EXPECT_EQ(Plan(VoxelSpace3{shell, grid}, {{0.2, 0.2, 0.2}, {4, 2, 2}, Search::kAStar}).status,
            PlanStatus::kGoalInCollision);  // on the closed boundary
  EXPECT_EQ(Plan(VoxelSpace3{shell, grid}, {{0.2, 0.2, 0.2}, {7, 2, 2}, Search::kAStar}).status,
            PlanStatus::kOutOfBounds);
  EXPECT_EQ(
      Plan(VoxelSpace3{shell, grid}, {{0.2, 0.2, 0.2}, {5.5, 5.5, 5.5}, Search::kAStar}).status,
      PlanStatus::kFound);
}

TEST(VoxelPlanning, DeadlineStopsTheSearch) {
  // A wall across the frame: without a deadline the search would expand half of
  // it before answering no_path; a past deadline stops it at the first check.
  const std::vector<ConvexObstacle3> wall = {Box({50, -1, -1}, {51, 101, 101})};
  const VoxelFrame f{{0, 0, 0}, 1.0, 100, 100, 100};
  const VoxelGrid grid = Voxelize(wall, f);
  for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
    const PathPlan3 p =
        Plan(VoxelSpace3{wall, grid}, {{0.5, 0.5, 0.5},
                                       {99.5, 0.5, 99.5},
                                       search,
                                       geometry::Deadline(geometry::Deadline::Clock::now())});
    EXPECT_EQ(p.status, PlanStatus::kTimeout) << SearchName(search);
  }
}

}  // namespace
}  // namespace cspace::planner
