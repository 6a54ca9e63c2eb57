// Conservative line of sight on voxel grids (voxel_3d.h: SegmentFreeOnGrid),
// and C-space grids made voxel grids.
#include <algorithm>
#include <cmath>

#include "cspace/geometry/index_math.h"
#include "cspace/planner/voxel_3d.h"

namespace cspace::planner {

VoxelGrid VoxelGridFromBits(const geometry::BitGrid& cspace) {
  const geometry::GridFrame& f = cspace.frame();
  const bool flat = f.Dimension() == 2;
  VoxelGrid out;
  out.frame = {
      {f.origin.x, f.origin.y, flat ? -0.5 * f.cell : f.origin.z}, f.cell, f.nx, f.ny, f.nz};
  out.blocked.assign(f.Cells(), 0);
  std::size_t n = 0;
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i, ++n) out.blocked[n] = cspace.Get(i, j, k) ? 1 : 0;
    }
  }
  return out;
}

bool SegmentFreeOnGrid(const VoxelGrid& grid, const geometry::Point3& p,
                       const geometry::Point3& q) {
  const VoxelFrame& f = grid.frame;
  const double a[3] = {p.x, p.y, p.z}, b[3] = {q.x, q.y, q.z};
  const double o[3] = {f.origin.x, f.origin.y, f.origin.z};
  const int n[3] = {f.nx, f.ny, f.nz};
  double d[3];
  int axis = 0;
  for (int c = 0; c < 3; ++c) {
    d[c] = b[c] - a[c];
    if (std::abs(d[c]) > std::abs(d[axis])) axis = c;
  }
  const double widen = 1e-9;  // of a voxel
  // Voxel coordinates of the segment: u(t) = (a + t d - o) / voxel.
  const auto u = [&](int c, double t) { return (a[c] + t * d[c] - o[c]) / f.voxel; };
  const double ua = u(axis, 0), ub = u(axis, 1);
  const int s0 = geometry::FloorIndex(std::min(ua, ub) - widen, -1, n[axis]);
  const int s1 = geometry::FloorIndex(std::max(ua, ub) + widen, -1, n[axis]);
  for (int s = s0; s <= s1; ++s) {
    // The part of the segment in the closed slab [s, s + 1] of the axis.
    double t0 = 0, t1 = 1;
    if (d[axis] != 0) {
      const double ta = (s - widen - ua) / (ub - ua), tb = (s + 1 + widen - ua) / (ub - ua);
      t0 = std::max(0.0, std::min(ta, tb));
      t1 = std::min(1.0, std::max(ta, tb));
      if (t0 > t1) continue;
    }
    int lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      if (c == axis) {
        lo[c] = hi[c] = s;
        continue;
      }
      const double v0 = u(c, t0), v1 = u(c, t1);
      lo[c] = geometry::FloorIndex(std::min(v0, v1) - widen, -1, n[c]);
      hi[c] = geometry::FloorIndex(std::max(v0, v1) + widen, -1, n[c]);
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int i = lo[0]; i <= hi[0]; ++i) {
          if (!grid.Inside(i, j, k) || grid.Blocked(i, j, k)) return false;
        }
      }
    }
  }
  return true;
}

}  // namespace cspace::planner
