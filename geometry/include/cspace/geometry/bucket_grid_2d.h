#pragma once
// A uniform grid of buckets over a box: the one broad phase of the 2D code
// (the convolution arrangement's candidate pairs, interior pruning, hole
// nesting in validation, and the planner's rasterization and line of sight).
// Which cells a segment touches is decided conservatively in floating point
// with a caller's margin; every decision that matters is exact and made by
// the caller on the candidates.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "cspace/geometry/index_math.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// Cell (c, r) is the closed rectangle [x0 + c cw, x0 + (c + 1) cw] x
// [y0 + r ch, y0 + (r + 1) ch], for 0 <= c < nx and 0 <= r < ny.
struct BucketGrid {
  double x0 = 0.0, y0 = 0.0, cw = 1.0, ch = 1.0;
  int nx = 1, ny = 1;

  // nx x ny cells over `box`; an extent that is zero (or not a positive
  // finite number) gets a single cell of size 1 along that axis.
  static BucketGrid Over(const Box2& box, int nx, int ny);

  std::size_t Cells() const { return std::size_t(nx) * ny; }
  std::size_t Cell(int c, int r) const { return std::size_t(r) * nx + c; }
  // floor((x - x0) / cw) clamped to [lo, hi] before conversion, so far or
  // non-finite coordinates cost nothing and never overflow (index_math.h).
  int Col(double x, int lo, int hi) const { return FloorIndex((x - x0) / cw, lo, hi); }
  int Row(double y, int lo, int hi) const { return FloorIndex((y - y0) / ch, lo, hi); }
  // The column (row) of x (y), clamped into the grid.
  int ColIn(double x) const { return Col(x, 0, nx - 1); }
  int RowIn(double y) const { return Row(y, 0, ny - 1); }

  // Calls f(c, r) for every cell of the grid whose closed rectangle the
  // closed segment ab may meet, widened by mx along x and my along y: column
  // by column, the segment's y-range over the column (interpolated, the
  // rounding covered by the margin). Cells outside the grid are skipped, so
  // a segment partly or wholly outside costs only its in-grid part. Stops and
  // returns false as soon as f returns false. O(cells visited).
  template <class F>
  bool ForCellsNear(Point2 a, Point2 b, double mx, double my, F&& f) const {
    const double xlo = std::min(a.x, b.x), xhi = std::max(a.x, b.x);
    const int c0 = std::max(0, Col(xlo - mx, -1, nx)), c1 = std::min(nx - 1, Col(xhi + mx, -1, nx));
    const double slope = a.x != b.x ? (b.y - a.y) / (b.x - a.x) : 0.0;
    for (int c = c0; c <= c1; ++c) {
      double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
      if (a.x != b.x) {
        const double xa = std::max(x0 + c * cw - mx, xlo);
        const double xb = std::min(x0 + (c + 1) * cw + mx, xhi);
        if (xa <= xb) {
          const double ya = a.y + (xa - a.x) * slope;
          const double yb = a.y + (xb - a.x) * slope;
          lo = std::max(lo, std::min(ya, yb));
          hi = std::min(hi, std::max(ya, yb));
        }
      }
      const int r0 = std::max(0, Row(lo - my, -1, ny)), r1 = std::min(ny - 1, Row(hi + my, -1, ny));
      for (int r = r0; r <= r1; ++r) {
        if (!f(c, r)) return false;
      }
    }
    return true;
  }

  // Calls f(c, r) for every cell the closed box meets (clamped into the grid).
  template <class F>
  void ForCellsOfBox(const Box2& box, F&& f) const {
    for (int r = RowIn(box.y0), r1 = RowIn(box.y1); r <= r1; ++r) {
      for (int c = ColIn(box.x0), c1 = ColIn(box.x1); c <= c1; ++c) f(c, r);
    }
  }
};

// The items of every cell of a grid in compressed rows: built once from
// (cell, item) pairs in any order; a cell's items keep the pairs' order.
// O(cells + pairs) time and memory.
class CellBuckets {
 public:
  CellBuckets() = default;
  CellBuckets(std::size_t cells,
              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& entries);

  std::span<const std::uint32_t> Items(std::size_t cell) const {
    return {ids_.data() + first_[cell], ids_.data() + first_[cell + 1]};
  }

 private:
  std::vector<std::uint32_t> first_, ids_;
};

}  // namespace cspace::geometry
