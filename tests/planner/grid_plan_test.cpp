// Planning on C-space grids made by volume translation (plan.h:
// OccupancySpace3): conservative sight against dense sampling, and paths
// checked against the exact C-obstacle of analytic solids.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/volume_translation.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/voxel_3d.h"

namespace cspace::planner {
namespace {

namespace gm = cspace::geometry;

// The voxel grid holds exactly the set cells, on rows of one word, of
// several, and ending mid-word; a 2D grid becomes one layer around z = 0.
TEST(GridSight, VoxelGridFromBitsKeepsEveryCell) {
  std::mt19937 rng(17);
  for (const int nx : {5, 64, 70, 130}) {
    for (const int nz : {1, 3}) {
      const gm::GridFrame f{{-1, 2, 0.5}, 0.5, nx, 6, nz};
      gm::BitGrid bits(f);
      std::bernoulli_distribution on(0.3);
      for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < f.ny; ++j) {
          for (int i = 0; i < nx; ++i) {
            if (on(rng)) bits.Set(i, j, k);
          }
        }
      }
      const VoxelGrid grid = VoxelGridFromBits(bits);
      ASSERT_EQ(grid.blocked.size(), f.Cells());
      for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < f.ny; ++j) {
          for (int i = 0; i < nx; ++i) {
            ASSERT_EQ(grid.Blocked(i, j, k), bits.Get(i, j, k)) << nx << " " << i << " " << j;
          }
        }
      }
      EXPECT_EQ(grid.frame.origin.z, nz == 1 ? -0.25 : 0.5);
    }
  }
}

// Sight never accepts a segment with a sampled point in a blocked voxel (or
// off the frame), and accepts some segments.
TEST(GridSight, NeverAcceptsASegmentThroughABlockedVoxel) {
  std::mt19937 rng(99);
  VoxelGrid grid;
  grid.frame = {{-1, -2, 0.5}, 0.25, 23, 17, 9};
  std::bernoulli_distribution wall(0.04);
  grid.blocked.resize(grid.frame.Cells());
  for (auto& b : grid.blocked) b = wall(rng) ? 1 : 0;
  std::uniform_real_distribution<double> x(-1.1, 4.9), y(-2.1, 2.3), z(0.4, 2.8), t(0, 1);
  int accepted = 0;
  for (int n = 0; n < 3000; ++n) {
    gm::Point3 p{x(rng), y(rng), z(rng)};
    // Short and long segments, and axis-parallel ones along cell faces.
    gm::Point3 q{x(rng), y(rng), z(rng)};
    if (n % 3 == 0) q = {p.x + 0.3 * (t(rng) - 0.5), p.y + 0.3 * (t(rng) - 0.5), p.z};
    if (n % 7 == 0) {
      p.y = -1.0;
      q = {p.x + 1.5, -1.0, p.z};
    }
    const bool free = SegmentFreeOnGrid(grid, p, q);
    accepted += free;
    if (!free) continue;
    for (int m = 0; m <= 400; ++m) {
      const double s = m / 400.0;
      const gm::Point3 r{p.x + s * (q.x - p.x), p.y + s * (q.y - p.y), p.z + s * (q.z - p.z)};
      const int i = int(std::floor((r.x - grid.frame.origin.x) / grid.frame.voxel));
      const int j = int(std::floor((r.y - grid.frame.origin.y) / grid.frame.voxel));
      const int k = int(std::floor((r.z - grid.frame.origin.z) / grid.frame.voxel));
      ASSERT_TRUE(grid.Inside(i, j, k) && !grid.Blocked(i, j, k)) << "segment " << n;
    }
  }
  EXPECT_GT(accepted, 300);
}

// The distance from c to the segment pq.
double SegmentDistance(const gm::Point3& c, const gm::Point3& p, const gm::Point3& q) {
  const double dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
  const double len2 = dx * dx + dy * dy + dz * dz;
  double t = len2 > 0 ? ((c.x - p.x) * dx + (c.y - p.y) * dy + (c.z - p.z) * dz) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x + t * dx - c.x, ey = p.y + t * dy - c.y, ez = p.z + t * dz - c.z;
  return std::sqrt(ex * ex + ey * ey + ez * ez);
}

// A ball obstacle and a ball robot: the exact C-obstacle is the ball of the
// summed radii. Paths from both searches keep every segment out of it.
TEST(GridPlan, PathsAvoidTheExactCobstacle) {
  const gm::Point3 c{0.1, 0.05, -0.02};
  const double r1 = 0.45, r2 = 0.15;
  for (const int dim : {2, 3}) {
    const gm::GridFrame f{{-1, -1, dim == 3 ? -1.0 : 0.0}, 0.05, 40, 40, dim == 3 ? 40 : 1};
    const auto obstacle = gm::RasterizeConservative(gm::ImplicitSolid::Sphere(c, r1), f, {});
    const auto offsets =
        gm::ConservativeOffsets(gm::ImplicitSolid::Sphere({0, 0, 0}, r2), f.cell, dim, 1 << 20, {});
    const auto cspace = gm::Dilate(obstacle.value(), offsets.value(), gm::Outside::kFree, {});
    const VoxelGrid grid = VoxelGridFromBits(cspace.value());
    for (const Search search : {Search::kAStar, Search::kAnyAngle}) {
      const gm::Point3 start{-0.9, -0.1, 0}, goal{0.9, 0.2, 0};
      const PathPlan3 plan = Plan(OccupancySpace3{grid}, {start, goal, search});
      ASSERT_EQ(plan.status, PlanStatus::kFound) << dim << "D " << SearchName(search);
      ASSERT_GE(plan.path.size(), 3u);
      EXPECT_EQ(plan.path.front(), start);
      EXPECT_EQ(plan.path.back(), goal);
      // The C-obstacle's centre in the plane z = 0 (2D: the slice's).
      const gm::Point3 centre{c.x, c.y, dim == 3 ? c.z : 0.0};
      const double R = dim == 3 ? r1 + r2 : std::sqrt((r1 + r2) * (r1 + r2) - c.z * c.z);
      for (std::size_t k = 1; k < plan.path.size(); ++k) {
        EXPECT_GT(SegmentDistance(centre, plan.path[k - 1], plan.path[k]), R);
      }
      // Around the ball: longer than the straight line.
      EXPECT_GT(plan.length, std::hypot(1.8, 0.3));
    }
  }
}

TEST(GridPlan, WallIsNoPathAndBlockedEndpointsAreNamed) {
  const gm::GridFrame f{{0, 0, 0}, 0.1, 30, 20, 1};
  const auto wall =
      gm::RasterizeConservative(gm::ImplicitSolid::Box({1.4, -1, -1}, {1.6, 3, 1}), f, {});
  const VoxelGrid grid = VoxelGridFromBits(wall.value());
  EXPECT_EQ(Plan(OccupancySpace3{grid}, {{0.5, 1, 0}, {2.5, 1, 0}}).status, PlanStatus::kNoPath);
  EXPECT_EQ(Plan(OccupancySpace3{grid}, {{1.5, 1, 0}, {2.5, 1, 0}}).status,
            PlanStatus::kStartInCollision);
  EXPECT_EQ(Plan(OccupancySpace3{grid}, {{0.5, 1, 0}, {9, 1, 0}}).status, PlanStatus::kOutOfBounds);
  EXPECT_EQ(Plan(OccupancySpace3{grid}, {{0.5, 1, 0}, {1.0, 1, 0}}).status, PlanStatus::kFound);
}

}  // namespace
}  // namespace cspace::planner
