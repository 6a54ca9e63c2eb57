// Exact line of sight on voxel grids (voxel_3d.h: SegmentFreeOnGrid),
// and C-space grids made voxel grids.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "cspace/geometry/index_math.h"
#include "cspace/geometry/predicates_3d.h"
#include "cspace/planner/voxel_3d.h"

namespace cspace::planner {

VoxelGrid VoxelGridFromBits(const geometry::BitGrid& cspace) {
  const geometry::GridFrame& f = cspace.frame();
  const bool flat = f.Dimension() == 2;
  VoxelGrid out;
  out.frame = {
      {f.origin.x, f.origin.y, flat ? -0.5 * f.cell : f.origin.z}, f.cell, f.nx, f.ny, f.nz};
  out.blocked.assign(f.Cells(), 0);
  std::uint8_t* cell = out.blocked.data();
  for (int k = 0; k < f.nz; ++k) {
    for (int j = 0; j < f.ny; ++j, cell += f.nx) {
      // Word by word, skipping clear words (most of a C-space's free space).
      const std::uint64_t* row = cspace.Row(j, k);
      const int words = cspace.words_per_row();
      for (int w = 0; w < words; ++w) {
        // Bits past nx are 0 (BitGrid's invariant); masked all the same, as
        // they would index past the row.
        const int valid = w + 1 < words ? 64 : f.nx - 64 * w;
        const std::uint64_t mask =
            valid == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << valid) - 1;
        for (std::uint64_t bits = row[w] & mask; bits != 0; bits &= bits - 1) {
          cell[w * 64 + std::countr_zero(bits)] = 1;
        }
      }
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
  const double frame_lo[3] = {f.X(0), f.Y(0), f.Z(0)},
               frame_hi[3] = {f.X(n[0]), f.Y(n[1]), f.Z(n[2])};
  // The off-frame voxels are blocked, and their closed boxes cover all but
  // the open frame: the segment misses them exactly when both ends lie in
  // it (it is convex).
  double magnitude = 0;
  for (int c = 0; c < 3; ++c) {
    for (const double v : {a[c], b[c]}) {
      if (!(v > frame_lo[c] && v < frame_hi[c])) return false;
    }
    magnitude = std::max({magnitude, std::abs(frame_lo[c]), std::abs(frame_hi[c])});
  }
  double d[3];
  int axis = 0;
  for (int c = 0; c < 3; ++c) {
    d[c] = b[c] - a[c];
    if (std::abs(d[c]) > std::abs(d[axis])) axis = c;
  }
  // The walk below lists, in voxel coordinates computed in doubles, every
  // voxel within `widen` of the segment: wider than their rounding, so it
  // misses none the segment meets; each blocked one is then decided exactly.
  const double widen = 1e-9 + geometry::RoundingSlack(magnitude) / f.voxel;
  const auto u = [&](int c, double t) { return (a[c] + t * d[c] - o[c]) / f.voxel; };
  const double ua = u(axis, 0), ub = u(axis, 1);
  const int s0 = geometry::FloorIndex(std::min(ua, ub) - widen, 0, n[axis] - 1);
  const int s1 = geometry::FloorIndex(std::max(ua, ub) + widen, 0, n[axis] - 1);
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
      lo[c] = geometry::FloorIndex(std::min(v0, v1) - widen, 0, n[c] - 1);
      hi[c] = geometry::FloorIndex(std::max(v0, v1) + widen, 0, n[c] - 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int i = lo[0]; i <= hi[0]; ++i) {
          if (grid.Blocked(i, j, k) && geometry::SegmentMeetsBox(p, q, f.Box(i, j, k))) {
            return false;
          }
        }
      }
    }
  }
  return true;
}

}  // namespace cspace::planner
