#include "cspace/planner/rasterize_2d.h"

#include <random>

#include <gtest/gtest.h>

#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

// Does the closed square [x0,x1] x [y0,y1] meet the closed polygon? Exact.
bool SquareMeets(double x0, double y0, double x1, double y1, const geometry::PolygonWithHoles& p) {
  const geometry::Ring sq = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (size_t i = 0; i < 4; ++i) {
    if (SegmentHitsPolygons(sq[i], sq[(i + 1) % 4], {p})) return true;
  }
  // The polygon may lie wholly inside the square.
  return geometry::LocatePoint(p.outer[0], sq) != geometry::PointLocation::kOutside;
}

TEST(Rasterize, NeverMissesACellThatMeetsAPolygon) {
  const uint64_t seed = 3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  size_t over = 0, blocked_total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    auto v = geometry::ValidatePolygon(
        trial % 2 ? testing::RandomStar(rng, 5 + trial % 17, 3.0, 0.6, {u(rng), u(rng)})
                  : testing::SquareWithHoles(2, 4.0, 1.0 + 0.5 * u(rng)));
    ASSERT_TRUE(v.ok());
    const GridFrame frame{{-4.0 + 0.1 * u(rng), -4.0 + 0.1 * u(rng)}, 0.13 + 0.05 * u(rng), 70, 70};
    const OccupancyGrid grid = RasterizeConservative({v.value()}, frame);
    for (int j = 0; j < frame.height; ++j) {
      for (int i = 0; i < frame.width; ++i) {
        const double x0 = frame.origin.x + i * frame.resolution,
                     y0 = frame.origin.y + j * frame.resolution;
        const bool meets =
            SquareMeets(x0, y0, x0 + frame.resolution, y0 + frame.resolution, v.value());
        if (meets) {
          ASSERT_TRUE(grid.Blocked(i, j))
              << "seed " << seed << " trial " << trial << " cell " << i << "," << j;
        }
        over += grid.Blocked(i, j) && !meets;
        blocked_total += grid.Blocked(i, j);
      }
    }
  }
  // Over-approximation only by the margin: a handful of cells.
  EXPECT_LT(over, blocked_total / 100 + 1);
}

TEST(PlanOnCspaceGrid, PathAroundABoxIsFreeAndNearShortest) {
  const geometry::PolygonSet c_obstacles = {testing::Rectangle(-1, -1, 1, 1)};
  const GridFrame frame{{-5, -5}, 0.05, 200, 200};
  const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
  const PathPlan plan = PlanOnCspaceGrid(c_obstacles, grid, frame, {-3, 0}, {3, 0}, {});
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  for (size_t k = 1; k < plan.path.size(); ++k) {
    ASSERT_FALSE(SegmentHitsPolygons(plan.path[k - 1], plan.path[k], c_obstacles));
  }
  // Shortest: over a corner, 2 * (2 + sqrt(5))... via (-1,1) and (1,1): 2*sqrt(5) + 2.
  const double shortest = 2 * std::sqrt(5.0) + 2;
  EXPECT_GE(plan.length, shortest);
  EXPECT_LE(plan.length, shortest * 1.0825 + 2 * std::sqrt(2.0) * frame.resolution);
}

TEST(PlanOnCspaceGrid, StartAndGoalInCollisionAndOutOfBounds) {
  const geometry::PolygonSet c_obstacles = {testing::Rectangle(-1, -1, 1, 1)};
  const GridFrame frame{{-5, -5}, 0.1, 100, 100};
  const OccupancyGrid grid = RasterizeConservative(c_obstacles, frame);
  EXPECT_EQ(PlanOnCspaceGrid(c_obstacles, grid, frame, {0, 0}, {3, 0}, {}).status,
            PlanStatus::kStartInCollision);
  EXPECT_EQ(PlanOnCspaceGrid(c_obstacles, grid, frame, {3, 0}, {1, 0}, {}).status,
            PlanStatus::kGoalInCollision);
  EXPECT_EQ(PlanOnCspaceGrid(c_obstacles, grid, frame, {3, 0}, {9, 0}, {}).status,
            PlanStatus::kOutOfBounds);
}

}  // namespace
}  // namespace cspace::planner
