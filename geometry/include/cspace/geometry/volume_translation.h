#pragma once
// Configuration-space obstacles on grids by volume translation: Wang,
// "Computing Minkowski Sum of Periodic Surface Models" (2009), §5.1, Fig. 7
// (the union of the robot's translates that meet the obstacle), for an
// obstacle grid and a robot given as lattice cells.
//
// Two semantics, both on one frame:
// - Discrete (a voxel robot): the robot is a set of cells placed by whole-cell
//   translations; cell q of the C-space is blocked when q + r is blocked for
//   some robot cell r. Dilate and DilateDirect compute exactly this.
// - Continuous (a solid robot and obstacle, implicit_solid.h): the offsets of
//   ConservativeOffsets make the same dilation mark every half-open cell that
//   meets the exact C-obstacle O (+) (-R) (proof at ConservativeOffsets).

#include <cstddef>
#include <optional>
#include <vector>

#include "cspace/geometry/bit_grid.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/result.h"

namespace cspace::geometry {

// A robot cell relative to the robot's reference cell. dz = 0 in 2D.
struct CellOffset {
  int dx = 0, dy = 0, dz = 0;
  friend bool operator==(const CellOffset&, const CellOffset&) = default;
};

// What a robot cell off the grid meets: nothing (the obstacle grid is all
// there is), or an obstacle (the robot must stay on the map).
enum class Outside { kFree, kBlocked };

// The C-space of `obstacle` for the robot `offsets`: cell q is set when
// obstacle(q + r) for some offset r (off the grid: per `outside`). The
// reference implementation, Fig. 7's loop read per output cell (it stops at
// the first hit); only the cells of [lo, hi) are decided (the rest stay 0),
// all of them when no window is given. Errors: kCancelled.
// O(window cells * |offsets|).
struct CellWindow {
  int lo[3] = {0, 0, 0};
  int hi[3] = {0, 0, 0};  // exclusive
};
Result<BitGrid> DilateDirect(const BitGrid& obstacle, const std::vector<CellOffset>& offsets,
                             Outside outside, const Deadline& deadline,
                             const std::optional<CellWindow>& window = std::nullopt);

// The same grid, word-parallel: the offsets are merged into runs along x;
// for each distinct run length L the obstacle's rows are dilated by L once
// (log2 L shifted ORs of whole rows: D_L[x] = OR of row[x .. x + L)), and
// every run (dy, dz, x0, L) then ORs one shifted row of D_L into each output
// row. Bit for bit equal to DilateDirect (tested on seeded random grids).
// Binary data makes this exact and 64 cells per operation; an FFT correlation
// would cost O(N log N) per grid in doubles and need a threshold on its
// rounded counts. On up to `threads` threads (output rows split between
// them). Errors: kCancelled.
// O(rows * (runs * words + lengths * log(L) * words)), words = nx / 64 + pad.
Result<BitGrid> Dilate(const BitGrid& obstacle, const std::vector<CellOffset>& offsets,
                       Outside outside, const Deadline& deadline, int threads = 1);

// The 64-bit word operations Dilate does for these offsets on this frame
// (runs x rows x padded words, plus the row dilations): a budget callers
// check before they start. O(|offsets| log |offsets|).
double DilationWords(const GridFrame& frame, const std::vector<CellOffset>& offsets);

// The offsets that make the dilation conservative for a solid robot (its
// reference point at the origin), on cells of side `cell`:
// {j + e : lattice cell j = [j h, (j + 1) h) meets R (RasterizeConservative),
// e in {0, 1}^d}. Why: a point x of O (+) (-R) in output cell q is o - r with
// o in obstacle cell i, r in robot cell j, so x lies strictly between
// (i - j - 1) h and (i - j + 1) h on each axis and q = i - j - e for some e in
// {0, 1}^d: q + (j + e) = i is a blocked cell. dimension is 2 or 3 (2: the
// z = 0 slice, dz = 0). Errors: kLimitExceeded (Limit::kGridCells) when the
// robot is unbounded (Bounds() is nullopt: intersect it with a box) or spans
// over max_cells lattice cells; kCancelled. O(robot box cells).
Result<std::vector<CellOffset>> ConservativeOffsets(const ImplicitSolid& robot, double cell,
                                                    int dimension, std::size_t max_cells,
                                                    const Deadline& deadline);

}  // namespace cspace::geometry
