// Conservative rasterisation of an implicit solid (implicit_solid.h): a
// cell is kept unless the bounds of RangeRow prove psi > 0 on all of it.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/index_math.h"
#include "cspace/geometry/parallel_ranges.h"

namespace cspace::geometry {

namespace {

constexpr int kBlock = 8;

// The cells of `frame` the solid's bounding box reaches, one cell wider on
// each side; the whole frame when it is unbounded.
struct CellRange {
  int i0, i1, j0, j1, k0, k1;  // half-open
  bool Empty() const { return i0 >= i1 || j0 >= j1 || k0 >= k1; }
};

CellRange RangeOf(const ImplicitSolid& solid, const GridFrame& f) {
  CellRange r{0, f.nx, 0, f.ny, 0, f.nz};
  const auto box = solid.Bounds();
  if (!box) return r;
  const auto span = [&](double lo, double hi, double origin, int n, int* a, int* b) {
    *a = FloorIndex((lo - origin) / f.cell - 1, 0, n);
    *b = CeilIndex((hi - origin) / f.cell + 1, 0, n);
  };
  span(box->lo.x, box->hi.x, f.origin.x, f.nx, &r.i0, &r.i1);
  span(box->lo.y, box->hi.y, f.origin.y, f.ny, &r.j0, &r.j1);
  if (f.Dimension() == 3) {
    span(box->lo.z, box->hi.z, f.origin.z, f.nz, &r.k0, &r.k1);
  } else if (!(box->lo.z <= 0 && box->hi.z >= 0)) {
    r.k1 = 0;  // the z = 0 slice misses the solid
  }
  return r;
}

struct Bound {
  double lipschitz, magnitude, rho;  // rho: a cell's half diagonal
  // The rounding slack of psi's value v at a point of magnitude `at`.
  double Slack(double v, double at, double radius) const {
    return 1e-9 * (1 + std::abs(v) + lipschitz * radius + magnitude + at);
  }
};

double MaxAbs(const Point3& p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

enum class BlockState { kEmpty, kFull, kMixed };

// A block of cells [i0, i1) x [j0, j1) x [k0, k1) decided as a whole by the
// bounds of psi over the ball about its centre that holds it: empty when psi
// > 0 on all of it, full when psi < 0 on all of it.
BlockState DecideBlock(const ImplicitSolid& solid, const GridFrame& f, const Bound& bound,
                       const int lo[3], const int hi[3]) {
  const bool flat = f.Dimension() == 2;
  const Point3 c{f.origin.x + 0.5 * (lo[0] + hi[0]) * f.cell,
                 f.origin.y + 0.5 * (lo[1] + hi[1]) * f.cell,
                 flat ? 0.0 : f.origin.z + 0.5 * (lo[2] + hi[2]) * f.cell};
  const double ex = 0.5 * (hi[0] - lo[0]) * f.cell, ey = 0.5 * (hi[1] - lo[1]) * f.cell,
               ez = flat ? 0.0 : 0.5 * (hi[2] - lo[2]) * f.cell;
  const double rho_b = std::sqrt(ex * ex + ey * ey + ez * ez);
  double below = 0, above = 0;
  solid.RangeRow(c, {0, 0, 0}, 1, {ex, ey, ez}, rho_b, &below, &above);
  const double slack = 2 * bound.Slack(0.5 * (below + above), MaxAbs(c), rho_b);
  if (below > slack) return BlockState::kEmpty;
  if (above < -slack) return BlockState::kFull;
  return BlockState::kMixed;
}

// Row (j, k) over cells [i0, i1), each decided by the bounds over its own ball.
void RasterizeRun(const ImplicitSolid& solid, const GridFrame& f, const Bound& bound, int i0,
                  int i1, int j, int k, std::vector<double>& lo, std::vector<double>& hi,
                  BitGrid& grid) {
  const int n = i1 - i0;
  lo.resize(static_cast<std::size_t>(n));
  hi.resize(static_cast<std::size_t>(n));
  const Point3 start = f.Center(i0, j, k);
  const double half = 0.5 * f.cell;
  solid.RangeRow(start, {f.cell, 0, 0}, n, {half, half, f.Dimension() == 2 ? 0.0 : half}, bound.rho,
                 lo.data(), hi.data());
  const double at = std::max(MaxAbs(start), MaxAbs(f.Center(i1 - 1, j, k)));
  for (int i = 0; i < n; ++i) {
    const double v = lo[static_cast<std::size_t>(i)];
    const double mid = 0.5 * (v + hi[static_cast<std::size_t>(i)]);
    if (!(v > bound.Slack(mid, at, bound.rho))) grid.Set(i0 + i, j, k);
  }
}

}  // namespace

Result<BitGrid> RasterizeConservative(const ImplicitSolid& solid, const GridFrame& frame,
                                      const Deadline& deadline, int threads) {
  BitGrid grid(frame);
  const CellRange range = RangeOf(solid, frame);
  if (range.Empty()) return grid;
  const bool flat = frame.Dimension() == 2;
  const Bound bound{solid.Lipschitz(), solid.Magnitude(),
                    0.5 * frame.cell * std::sqrt(flat ? 2.0 : 3.0)};
  const int bj = (range.j1 - range.j0 + kBlock - 1) / kBlock;
  const int bk = flat ? 1 : (range.k1 - range.k0 + kBlock - 1) / kBlock;
  std::atomic<bool> cancelled{false};
  ParallelRanges(std::size_t(bj) * bk, threads, 1, [&](std::size_t begin, std::size_t end) {
    std::vector<double> lo, hi;
    std::vector<BlockState> states;
    for (std::size_t s = begin; s < end && !cancelled; ++s) {
      if (deadline.Expired()) {
        cancelled = true;
        break;
      }
      const int j0 = range.j0 + int(s % bj) * kBlock, j1 = std::min(range.j1, j0 + kBlock);
      const int k0 = flat ? 0 : range.k0 + int(s / bj) * kBlock;
      const int k1 = flat ? 1 : std::min(range.k1, k0 + kBlock);
      states.clear();
      for (int i0 = range.i0; i0 < range.i1; i0 += kBlock) {
        const int first[3] = {i0, j0, k0}, last[3] = {std::min(range.i1, i0 + kBlock), j1, k1};
        states.push_back(DecideBlock(solid, frame, bound, first, last));
      }
      for (int k = k0; k < k1 && !cancelled; ++k) {
        for (int j = j0; j < j1; ++j) {
          // A row of a large solid is long work: the deadline is checked per row.
          if (deadline.Expired()) {
            cancelled = true;
            break;
          }
          for (std::size_t b = 0; b < states.size();) {
            std::size_t e = b + 1;
            while (e < states.size() && states[e] == states[b]) ++e;
            const int i0 = range.i0 + int(b) * kBlock,
                      i1 = std::min(range.i1, range.i0 + int(e) * kBlock);
            if (states[b] == BlockState::kMixed) {
              RasterizeRun(solid, frame, bound, i0, i1, j, k, lo, hi, grid);
            } else if (states[b] == BlockState::kFull) {
              for (int i = i0; i < i1; ++i) grid.Set(i, j, k);
            }
            b = e;
          }
        }
      }
    }
  });
  if (cancelled) return Error{Status::kCancelled, "the deadline passed while rasterising", {}};
  return grid;
}

}  // namespace cspace::geometry
