#pragma once
// Conservative voxelization of convex 3D C-obstacles and planning on it:
// 26-connected A* and Lazy Theta* with exact line of sight.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cspace/geometry/convex_obstacle_3d.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/types_3d.h"
#include "cspace/planner/grid_astar.h"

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
// from both ends to the first hit. Returns false when the deadline passed.
bool VoxelizeConservative(const std::vector<geometry::ConvexObstacle3>& obstacles,
                          const VoxelFrame& frame, const geometry::Deadline& deadline,
                          VoxelGrid& grid);

struct PathPlan3 {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<geometry::Point3> path;  // start, voxel centres (A*) or turning points, goal
  double length = 0.0;
  std::size_t expanded = 0;
  std::size_t cells = 0;
};

// 26-connected A* on the voxel grid: a move to any of the 26 neighbours costs
// its Euclidean length (1, sqrt 2, sqrt 3) and needs every voxel of its 2x2x2
// (or 2x2) block free, so the segment between centres stays in free voxels;
// the heuristic is the exact 3D octile distance. The path start -> centres ->
// goal is re-checked exactly against the C-obstacles (touching is collision).
// start_in_collision / goal_in_collision when the point lies in a C-obstacle
// or its voxel is blocked; out_of_bounds outside the frame.
PathPlan3 PlanVoxelAStar(const std::vector<geometry::ConvexObstacle3>& obstacles,
                         const VoxelGrid& grid, geometry::Point3 start, geometry::Point3 goal,
                         const geometry::Deadline& deadline);

// Lazy Theta* (Nash, Koenig & Tovey, AAAI 2010) on the same 26-neighbour
// graph, with line of sight decided exactly: a link is visible when the
// closed segment meets no C-obstacle (ConvexObstacle3::MeetsSegment). Links
// that fail fall back to grid moves. Every segment is re-checked.
PathPlan3 PlanVoxelAnyAngle(const std::vector<geometry::ConvexObstacle3>& obstacles,
                            const VoxelGrid& grid, geometry::Point3 start, geometry::Point3 goal,
                            const geometry::Deadline& deadline);

// Whether the closed segment pq meets any obstacle. Exact.
bool SegmentHitsObstacles(const geometry::Point3& p, const geometry::Point3& q,
                          const std::vector<geometry::ConvexObstacle3>& obstacles);

}  // namespace cspace::planner
