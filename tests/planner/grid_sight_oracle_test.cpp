// SegmentFreeOnGrid (voxel_3d.h) as the exact supercover: against every
// voxel's box tested by CGAL's exact do_intersect, off-frame voxels counted
// as blocked.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cgal_oracle_3d.h"
#include "cspace/planner/voxel_3d.h"

namespace cspace::planner {
namespace {

namespace gm = cspace::geometry;

// Segments here stay within one voxel of the frame, so the ring of off-frame
// voxels (index -1 and n) covers every off-frame point they can reach.
bool OracleFree(const VoxelGrid& grid, const gm::Point3& p, const gm::Point3& q) {
  const VoxelFrame& f = grid.frame;
  for (int k = -1; k <= f.nz; ++k) {
    for (int j = -1; j <= f.ny; ++j) {
      for (int i = -1; i <= f.nx; ++i) {
        if (grid.Inside(i, j, k) && !grid.Blocked(i, j, k)) continue;
        if (testing::CgalSegmentMeetsBox(p, q, f.Box(i, j, k))) return false;
      }
    }
  }
  return true;
}

void ExpectExact(const VoxelFrame& frame, std::uint64_t seed, bool on_lattice) {
  std::mt19937_64 rng(seed);
  VoxelGrid grid;
  grid.frame = frame;
  std::bernoulli_distribution wall(0.15);
  grid.blocked.resize(frame.Cells());
  for (auto& b : grid.blocked) b = wall(rng) ? 1 : 0;
  const int n[3] = {frame.nx, frame.ny, frame.nz};
  // Lattice points are voxel corners, face and edge midpoints and centres:
  // segments between them touch boxes exactly at corners, edges and faces.
  std::uniform_int_distribution<int> half[3] = {
      std::uniform_int_distribution<int>(-1, 2 * n[0] + 1),
      std::uniform_int_distribution<int>(-1, 2 * n[1] + 1),
      std::uniform_int_distribution<int>(-1, 2 * n[2] + 1)};
  std::uniform_real_distribution<double> t(-1.0, 1.0);
  const auto point = [&] {
    if (on_lattice) {
      return gm::Point3{frame.origin.x + half[0](rng) * frame.voxel / 2,
                        frame.origin.y + half[1](rng) * frame.voxel / 2,
                        frame.nz == 1 ? 0.0 : frame.origin.z + half[2](rng) * frame.voxel / 2};
    }
    return gm::Point3{
        frame.origin.x + (n[0] + 1) * frame.voxel * (t(rng) + 1) / 2 - frame.voxel / 2,
        frame.origin.y + (n[1] + 1) * frame.voxel * (t(rng) + 1) / 2 - frame.voxel / 2,
        frame.nz == 1 ? 0.0 : frame.origin.z + n[2] * frame.voxel * (t(rng) + 1) / 2};
  };
  int accepted = 0, refused = 0;
  for (int c = 0; c < 1500; ++c) {
    // Long segments, short ones (a lattice step of up to 1.5 voxels) and points.
    const gm::Point3 p = point();
    gm::Point3 q = c % 13 == 0 ? p : point();
    if (c % 2 == 0) {
      std::uniform_int_distribution<int> step(-3, 3);
      q = {p.x + step(rng) * frame.voxel / 2, p.y + step(rng) * frame.voxel / 2,
           frame.nz == 1 ? 0.0 : p.z + step(rng) * frame.voxel / 2};
    }
    const bool expected = OracleFree(grid, p, q);
    ASSERT_EQ(SegmentFreeOnGrid(grid, p, q), expected)
        << "seed " << seed << ", case " << c << ": (" << p.x << ", " << p.y << ", " << p.z
        << ") - (" << q.x << ", " << q.y << ", " << q.z << ")";
    (expected ? accepted : refused)++;
  }
  EXPECT_GT(accepted, 25) << "seed " << seed;
  EXPECT_GT(refused, 50) << "seed " << seed;
}

TEST(GridSightOracle, DyadicFramesWithExactContacts) {
  // z origin -voxel / 2 with one layer: the 2D form (VoxelGridFromBits).
  ExpectExact({{-1, -0.5, -0.125}, 0.25, 9, 7, 1}, 1, true);
  ExpectExact({{0.5, -2, 1}, 0.5, 5, 4, 3}, 2, true);
}

// Touching a blocked voxel's corner is refused; passing it by one ulp is
// accepted (a conservative test widened for rounding refuses both).
TEST(GridSightOracle, ABlockedCornerTouchedOrMissedByOneUlp) {
  VoxelGrid grid;
  grid.frame = {{0, 0, -0.125}, 0.25, 4, 4, 1};
  grid.blocked.assign(grid.frame.Cells(), 0);
  grid.blocked[grid.Index(2, 2, 0)] = 1;  // [0.5, 0.75]^2, corner (0.5, 0.5)
  const gm::Point3 p{0.25, 0.75, 0}, through{0.75, 0.25, 0};
  const gm::Point3 below{0.75, std::nextafter(0.25, 0.0), 0};
  EXPECT_FALSE(SegmentFreeOnGrid(grid, p, through));
  EXPECT_FALSE(OracleFree(grid, p, through));
  EXPECT_TRUE(SegmentFreeOnGrid(grid, p, below));
  EXPECT_TRUE(OracleFree(grid, p, below));
}

TEST(GridSightOracle, FarFromTheOriginWithRounding) {
  // Coordinates 1e7 voxels from the origin: every voxel coordinate rounds.
  ExpectExact({{987654.321, -976543.211, -0.05}, 0.1, 9, 8, 1}, 3, false);
  ExpectExact({{987654.321, -976543.211, -0.05}, 0.1, 9, 8, 1}, 4, true);
  ExpectExact({{-3.3, 1.7, 2.9}, 0.3, 5, 6, 4}, 5, false);
}

}  // namespace
}  // namespace cspace::planner
