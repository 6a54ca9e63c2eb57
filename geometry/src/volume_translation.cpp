#include "cspace/geometry/volume_translation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>

#include "cspace/geometry/index_math.h"
#include "cspace/geometry/parallel_ranges.h"

namespace cspace::geometry {

namespace {

using Word = std::uint64_t;
constexpr Word kOnes = ~Word{0};

bool Blocked(const BitGrid& g, int i, int j, int k, Outside outside) {
  if (!g.Inside(i, j, k)) return outside == Outside::kBlocked;
  return g.Get(i, j, k);
}

// One run of robot cells along x: (x0 .. x0 + length - 1, dy, dz).
struct Run {
  int dy, dz, x0, length;
};

std::vector<Run> Runs(std::vector<CellOffset> offsets) {
  std::sort(offsets.begin(), offsets.end(), [](const CellOffset& a, const CellOffset& b) {
    return std::tie(a.dz, a.dy, a.dx) < std::tie(b.dz, b.dy, b.dx);
  });
  offsets.erase(std::unique(offsets.begin(), offsets.end()), offsets.end());
  std::vector<Run> runs;
  for (const CellOffset& o : offsets) {
    if (!runs.empty() && runs.back().dy == o.dy && runs.back().dz == o.dz &&
        runs.back().x0 + runs.back().length == o.dx) {
      ++runs.back().length;
    } else {
      runs.push_back({o.dy, o.dz, o.dx, 1});
    }
  }
  return runs;
}

// The obstacle's rows with `pad` words on each side, every bit off the grid
// set to the outside value: bit x of a row (x in [-64 pad, 64 (words + pad)))
// is at position x + 64 pad.
class PaddedRows {
 public:
  PaddedRows(const BitGrid& g, int pad, Outside outside)
      : pad_(pad), stride_(g.words_per_row() + 2 * pad), rows_(g.frame().ny * g.frame().nz) {
    const Word fill = outside == Outside::kBlocked ? kOnes : 0;
    words_.assign(std::size_t(stride_) * rows_, fill);
    const int nx = g.frame().nx, w = g.words_per_row();
    const Word last_mask = (nx & 63) == 0 ? kOnes : (Word{1} << (nx & 63)) - 1;
    for (int r = 0; r < rows_; ++r) {
      const Word* src = g.words().data() + std::size_t(r) * w;
      Word* dst = Row(r) + pad;
      std::copy(src, src + w, dst);
      dst[w - 1] = (src[w - 1] & last_mask) | (fill & ~last_mask);
    }
  }
  Word* Row(int r) { return words_.data() + std::size_t(r) * stride_; }
  const Word* Row(int r) const { return words_.data() + std::size_t(r) * stride_; }
  int stride() const { return stride_; }
  int pad() const { return pad_; }
  int rows() const { return rows_; }

  // The 64 bits of a row starting at bit x (x + 64 pad >= 0, and the word
  // after the one holding x in the row).
  Word Bits(const Word* row, long x) const {
    const long at = x + 64L * pad_;
    const long w = at >> 6;
    const int s = int(at & 63);
    return s == 0 ? row[w] : (row[w] >> s) | (row[w + 1] << (64 - s));
  }

 private:
  int pad_, stride_, rows_;
  std::vector<Word> words_;
};

// dst[x] = src[x] | src[x + m] for every bit of every row (bits read past a
// row's end are taken from `fill`).
void OrShifted(const PaddedRows& src, PaddedRows& dst, int m, Word fill) {
  const int stride = src.stride(), q = m >> 6, s = m & 63;
  for (int r = 0; r < src.rows(); ++r) {
    const Word* a = src.Row(r);
    Word* out = dst.Row(r);
    for (int w = 0; w < stride; ++w) {
      const Word lo = w + q < stride ? a[w + q] : fill;
      const Word hi = w + q + 1 < stride ? a[w + q + 1] : fill;
      out[w] = a[w] | (s == 0 ? lo : (lo >> s) | (hi << (64 - s)));
    }
  }
}

// rows[x] := OR of rows[x .. x + length) by doubling.
void DilateRows(PaddedRows& rows, PaddedRows& scratch, int length, Word fill) {
  int have = 1;
  while (2 * have <= length) {
    OrShifted(rows, scratch, have, fill);
    std::swap(rows, scratch);
    have *= 2;
  }
  if (have < length) {
    OrShifted(rows, scratch, length - have, fill);
    std::swap(rows, scratch);
  }
}

}  // namespace

Result<BitGrid> DilateDirect(const BitGrid& obstacle, const std::vector<CellOffset>& offsets,
                             Outside outside, const Deadline& deadline,
                             const std::optional<CellWindow>& window) {
  const GridFrame& f = obstacle.frame();
  CellWindow w{{0, 0, 0}, {f.nx, f.ny, f.nz}};
  if (window) w = *window;
  BitGrid out(f);
  for (int k = std::max(0, w.lo[2]); k < std::min(f.nz, w.hi[2]); ++k) {
    if (deadline.Expired())
      return Error{Status::kCancelled, "the deadline passed while dilating", {}};
    for (int j = std::max(0, w.lo[1]); j < std::min(f.ny, w.hi[1]); ++j) {
      for (int i = std::max(0, w.lo[0]); i < std::min(f.nx, w.hi[0]); ++i) {
        for (const CellOffset& r : offsets) {
          if (Blocked(obstacle, i + r.dx, j + r.dy, k + r.dz, outside)) {
            out.Set(i, j, k);
            break;
          }
        }
      }
    }
  }
  return out;
}

Result<BitGrid> Dilate(const BitGrid& obstacle, const std::vector<CellOffset>& offsets,
                       Outside outside, const Deadline& deadline, int threads) {
  const GridFrame& f = obstacle.frame();
  BitGrid out(f);
  if (f.Cells() == 0 || offsets.empty()) return out;
  const std::vector<Run> runs = Runs(offsets);
  std::map<int, std::vector<Run>> by_length;
  long reach = 0;
  for (const Run& r : runs) {
    by_length[r.length].push_back(r);
    reach = std::max({reach, std::abs(long(r.x0)), std::abs(long(r.x0) + r.length)});
  }
  const int pad = int(reach / 64) + 2;
  const Word fill = outside == Outside::kBlocked ? kOnes : 0;
  const int w = out.words_per_row();
  const Word last_mask = (f.nx & 63) == 0 ? kOnes : (Word{1} << (f.nx & 63)) - 1;
  PaddedRows rows(obstacle, pad, outside), scratch(obstacle, pad, outside);
  std::atomic<bool> cancelled{false};
  int done_length = 1;
  for (const auto& entry : by_length) {
    // Named, not structured bindings: the lambda below captures them (clang 15 refuses
    // captured bindings).
    const int length = entry.first;
    const std::vector<Run>& group = entry.second;
    if (deadline.Expired())
      return Error{Status::kCancelled, "the deadline passed while dilating", {}};
    // The lengths ascend: dilating D_prev by (length - prev + 1) gives D_length.
    if (length > done_length) DilateRows(rows, scratch, length - done_length + 1, fill);
    done_length = length;
    const std::size_t out_rows = std::size_t(f.ny) * f.nz;
    ParallelRanges(out_rows, threads, 256, [&](std::size_t begin, std::size_t end) {
      for (std::size_t o = begin; o < end && !cancelled; ++o) {
        if ((o & 1023) == 0 && deadline.Expired()) cancelled = true;
        const int j = int(o % f.ny), k = int(o / f.ny);
        Word* dst = out.Row(j, k);
        for (const Run& r : group) {
          const int sj = j + r.dy, sk = k + r.dz;
          if (sj < 0 || sk < 0 || sj >= f.ny || sk >= f.nz) {
            if (outside == Outside::kBlocked) std::fill(dst, dst + w, kOnes);
            continue;
          }
          const Word* src = rows.Row(sk * f.ny + sj);
          for (int x = 0; x < w; ++x) dst[x] |= rows.Bits(src, 64L * x + r.x0);
        }
        dst[w - 1] &= last_mask;
      }
    });
    if (cancelled) return Error{Status::kCancelled, "the deadline passed while dilating", {}};
  }
  return out;
}

double DilationWords(const GridFrame& f, const std::vector<CellOffset>& offsets) {
  const std::vector<Run> runs = Runs(offsets);
  long reach = 0;
  int longest = 1;
  for (const Run& r : runs) {
    reach = std::max({reach, std::abs(long(r.x0)), std::abs(long(r.x0) + r.length)});
    longest = std::max(longest, r.length);
  }
  const double words = (f.nx + 63) / 64 + 2.0 * (reach / 64 + 2);
  const double rows = double(f.ny) * f.nz;
  return rows * words * (double(runs.size()) + 2 * std::log2(double(longest)) + 2);
}

Result<std::vector<CellOffset>> ConservativeOffsets(const ImplicitSolid& robot, double cell,
                                                    int dimension, std::size_t max_cells,
                                                    const Deadline& deadline) {
  const auto box = robot.Bounds();
  if (!box) {
    Error e{Status::kLimitExceeded,
            "the robot is unbounded (a half-space or periodic model): intersect it with a box",
            {}};
    e.limit = Limit::kGridCells;
    return e;
  }
  // Lattice cells [j h, (j + 1) h) reaching the box, one more on each side.
  const auto span = [&](double lo, double hi, int* a, int* n) {
    const double big = 1e9;
    *a = FloorIndex(lo / cell, -int(big), int(big)) - 1;
    *n = std::max(0, CeilIndex(hi / cell, -int(big), int(big)) + 1 - *a);
  };
  int i0, nx, j0, ny, k0 = 0, nz = 1;
  span(box->lo.x, box->hi.x, &i0, &nx);
  span(box->lo.y, box->hi.y, &j0, &ny);
  if (dimension == 3) span(box->lo.z, box->hi.z, &k0, &nz);
  if (double(nx) * ny * nz > double(max_cells)) {
    Error e{Status::kLimitExceeded,
            "the robot spans " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                std::to_string(nz) + " cells, over the limit of " + std::to_string(max_cells),
            {}};
    e.limit = Limit::kGridCells;
    return e;
  }
  GridFrame frame{{i0 * cell, j0 * cell, dimension == 3 ? k0 * cell : 0.0}, cell, nx, ny, nz};
  auto cells = RasterizeConservative(robot, frame, deadline);
  if (!cells.ok()) return cells.error();
  std::vector<CellOffset> out;
  const int ez = dimension == 3 ? 1 : 0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        if (!cells.value().Get(i, j, k)) continue;
        for (int e = 0; e < (ez ? 8 : 4); ++e) {
          out.push_back({i0 + i + (e & 1), j0 + j + ((e >> 1) & 1), k0 + k + ((e >> 2) & 1)});
        }
      }
    }
  }
  // Each cell was added up to 2^d times: keep one.
  std::sort(out.begin(), out.end(), [](const CellOffset& a, const CellOffset& b) {
    return std::tie(a.dz, a.dy, a.dx) < std::tie(b.dz, b.dy, b.dx);
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace cspace::geometry
