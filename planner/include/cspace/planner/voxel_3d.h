#pragma once
// Conservative voxelization of convex 3D C-obstacles (planned on by plan.h).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::planner {

// Voxel (i, j, k) is the closed box [X(i), X(i+1)] x [Y(j), Y(j+1)] x
// [Z(k), Z(k+1)] with X(i) = origin.x + i * voxel (one rounding, the same for
// both neighbours of a face, so the boxes tile the frame exactly).
struct VoxelFrame {
  geometry::Point3 origin;
  double voxel = 1.0;
  int nx = 0, ny = 0, nz = 0;

  std::size_t Cells() const { return std::size_t(nx) * ny * nz; }
  double X(int i) const { return origin.x + i * voxel; }
  double Y(int j) const { return origin.y + j * voxel; }
  double Z(int k) const { return origin.z + k * voxel; }
  geometry::Box3 Box(int i, int j, int k) const {
    return {{X(i), Y(j), Z(k)}, {X(i + 1), Y(j + 1), Z(k + 1)}};
  }
  geometry::Point3 Center(int i, int j, int k) const {
    return {origin.x + (i + 0.5) * voxel, origin.y + (j + 0.5) * voxel,
            origin.z + (k + 0.5) * voxel};
  }
};

struct VoxelGrid {
  VoxelFrame frame;
  std::vector<std::uint8_t> blocked;  // x fastest, then y, then z

  bool Inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < frame.nx && j < frame.ny && k < frame.nz;
  }
  std::size_t Index(int i, int j, int k) const {
    return (std::size_t(k) * frame.ny + j) * frame.nx + i;
  }
  bool Blocked(int i, int j, int k) const { return blocked[Index(i, j, k)] != 0; }
};

// Blocks exactly the voxels whose closed box meets a C-obstacle (closed),
// decided by ConvexObstacle3::MeetsBox. Per obstacle only the voxels of its
// bounding box are visited; in each row the blocked voxels are contiguous (a
// convex set meets an interval of a row of boxes), so a row costs the tests
// from both ends to the first hit. Errors: kCancelled (the deadline passed).
geometry::Result<VoxelGrid> VoxelizeConservative(
    const std::vector<geometry::ConvexObstacle3>& obstacles, const VoxelFrame& frame,
    const geometry::Deadline& deadline);

// Whether the closed segment pq meets any obstacle. Exact.
bool SegmentHitsObstacles(const geometry::Point3& p, const geometry::Point3& q,
                          const std::vector<geometry::ConvexObstacle3>& obstacles);

// A C-space grid (volume_translation.h: a set cell may meet the
// C-obstacle, a clear one's half-open box does not) as a voxel grid to plan
// on. A 2D grid becomes one layer [-cell / 2, cell / 2) in z, so its points
// have z = 0. O(cells).
VoxelGrid VoxelGridFromBits(const geometry::BitGrid& cspace);

// Whether the closed segment pq stays in clear voxels: no blocked voxel's
// closed box meets it (so every point of it lies only in clear voxels'
// boxes), and it stays in the open frame (off the frame counts as blocked).
// Exact, the supercover decided by SegmentMeetsBox: it refuses a segment that
// only touches a blocked voxel's corner, and accepts one that passes it by
// any margin. Walks the slabs of the segment's longest axis: O(length in
// voxels).
bool SegmentFreeOnGrid(const VoxelGrid& grid, const geometry::Point3& p, const geometry::Point3& q);

}  // namespace cspace::planner
