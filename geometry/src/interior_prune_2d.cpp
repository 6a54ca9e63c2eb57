#include "interior_prune_2d.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/index_math.h"
#include "cspace/geometry/parallel_ranges.h"

namespace cspace::geometry::internal {
namespace {

// Cells per side per square root of the segment count. Coarser grids certify
// fewer segments and leave more crossings to the arrangement; on stars and
// spirals of 3k to 130k reduced segments the total was least near 1
// (MinkowskiSum on one thread, best of five, with this constant varied: the
// spiky star 2000 (+) 200 of cspace-bench minkowski2d took 686 ms at 4,
// 293 ms at 1 and 304 ms at 0.5, with 16 large translates).
constexpr double kCellsPerSqrtSegment = 1.0;
// Translates of the polygon with more vertices (each costs its perimeter in cells).
constexpr size_t kLargeTranslates = 4;
// The rows [r0, r1) of a grid of n x n cells over the segments' box. Bands
// of one grid share its cell geometry, so a cell is decided the same way in
// whichever band holds it; each band is filled and read on its own, and a
// segment or edge that misses a band's rows costs that band nothing.
class CellGrid {
 public:
  CellGrid(const BucketGrid& g, int r0, int r1) : g_(g), n_(g.nx), r0_(r0), r1_(r1) {
    margin_x_ = 1e-6 * g_.cw;
    margin_y_ = 1e-6 * g_.ch;
    const size_t cells = static_cast<size_t>(n_) * rows();
    inside_.assign(cells, 0);
    stamp_.assign(cells, UINT32_MAX);
    rows_.resize(rows());
    // Row-wise "next undecided cell" links (path-compressed): a cell leaves
    // them once it is known inside, so each is painted once. Cells that no
    // segment touches are never linked in; one sentinel per row ends it.
    next_.resize(static_cast<size_t>(n_ + 1) * rows());
    for (size_t k = 0; k < next_.size(); ++k) next_[k] = static_cast<uint32_t>(k);
    needed_.assign(cells, 0);
  }

  // Declares the cells segment s touches as the ones to decide.
  void Need(const OrientedSegment& s) {
    ForCells(s.from.Rounded(), s.to.Rounded(), [&](size_t cell) {
      if (!needed_[cell]) ++undecided_;
      needed_[cell] = 1;
      return true;
    });
  }
  // Links every row past the cells nobody needs; call once after Need().
  void Link() {
    for (int r = 0; r < rows(); ++r) {
      for (int c = 0; c < n_; ++c) {
        if (!needed_[Local(c, r)]) next_[Slot(r, c)] = static_cast<uint32_t>(Slot(r, c + 1));
      }
    }
  }
  size_t undecided() const { return undecided_; }

  // Whether any undecided cell of the band lies in the box [x0,x1] x [y0,y1].
  bool AnyUndecided(double x0, double y0, double x1, double y1) {
    const int c0 = g_.ColIn(x0), c1 = g_.ColIn(x1);
    const int ra = std::max(g_.RowIn(y0), r0_), rb = std::min(g_.RowIn(y1), r1_ - 1);
    for (int r = ra; r <= rb; ++r) {
      if (Find(r - r0_, c0) <= c1) return true;
    }
    return false;
  }
  // Whether a and b are less than a cell apart in x and in y.
  bool WithinCell(const Point2& a, const Point2& b) const {
    return std::fabs(a.x - b.x) < g_.cw && std::fabs(a.y - b.y) < g_.ch;
  }

  // Calls f(cell) for every cell of the band the closed segment may touch,
  // with a margin far above the rounding of the interpolation (the band's
  // local cell index); stops when f is false. The rows a walk can reach lie
  // within the segment's y-range widened by the margin, so a segment whose
  // range misses the band is not walked.
  template <class F>
  bool ForCells(Point2 a, Point2 b, F f) const {
    const int ra = g_.Row(std::min(a.y, b.y) - margin_y_, -1, g_.ny);
    const int rb = g_.Row(std::max(a.y, b.y) + margin_y_, -1, g_.ny);
    if (rb < r0_ || ra >= r1_) return true;
    return g_.ForCellsNear(a, b, margin_x_, margin_y_, [&](int c, int r) {
      return r < r0_ || r >= r1_ || f(Local(c, r - r0_));
    });
  }

  // Marks the band's cells wholly inside the polygon `rings` moved by t
  // (even-odd over its rings): no edge comes within the margin of the cell
  // and its centre is inside. Returns the cells visited.
  size_t AddTranslate(const std::vector<const Ring*>& rings, Point2 t, uint32_t id) {
    size_t visits = 0;
    int r_lo = rows(), r_hi = -1;
    for (const Ring* ring : rings) {
      const size_t m = ring->size();
      for (size_t i = 0; i < m; ++i) {
        const Point2 a{(*ring)[i].x + t.x, (*ring)[i].y + t.y};
        const Point2 b{(*ring)[(i + 1) % m].x + t.x, (*ring)[(i + 1) % m].y + t.y};
        // The stamps matter only on undecided cells, and every cell the
        // walk reaches lies in the edge's box widened by the margins.
        if (AnyUndecided(std::min(a.x, b.x) - margin_x_, std::min(a.y, b.y) - margin_y_,
                         std::max(a.x, b.x) + margin_x_, std::max(a.y, b.y) + margin_y_)) {
          ForCells(a, b, [&](size_t cell) {
            stamp_[cell] = id;
            ++visits;
            return true;
          });
        }
        // Crossings of the edge with the rows' centre lines, half-open in y.
        const double ylo = std::min(a.y, b.y), yhi = std::max(a.y, b.y);
        const int ra = CeilIndex((ylo - g_.y0) / g_.ch - 0.5, r0_, r1_);
        const int rb = FloorIndex((yhi - g_.y0) / g_.ch - 0.5, r0_ - 1, r1_ - 1);
        for (int r = ra; r <= rb; ++r) {
          const double yc = g_.y0 + (r + 0.5) * g_.ch;
          if (!(ylo <= yc && yc < yhi)) continue;
          rows_[r - r0_].push_back(a.x + (yc - a.y) / (b.y - a.y) * (b.x - a.x));
          r_lo = std::min(r_lo, r - r0_);
          r_hi = std::max(r_hi, r - r0_);
        }
      }
    }
    for (int r = r_lo; r <= r_hi; ++r) {
      std::vector<double>& xs = rows_[r];
      std::sort(xs.begin(), xs.end());
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {
        const int c0 = CeilIndex((xs[k] - g_.x0) / g_.cw - 0.5, 0, n_);
        const int c1 = FloorIndex((xs[k + 1] - g_.x0) / g_.cw - 0.5, -1, n_ - 1);
        if (c0 > c1) continue;
        for (int c = Find(r, c0); c <= c1; c = Find(r, c + 1)) {
          const size_t cell = Local(c, r);
          ++visits;
          if (stamp_[cell] == id) continue;  // this translate's boundary is near
          inside_[cell] = 1;
          --undecided_;
          next_[Slot(r, c)] = static_cast<uint32_t>(Slot(r, c + 1));
        }
      }
      xs.clear();
    }
    return visits;
  }

  bool Inside(size_t cell) const { return inside_[cell] != 0; }

 private:
  int rows() const { return r1_ - r0_; }
  // Row r and slots below are the band's own (0 is the band's first row).
  size_t Local(int c, int r) const { return static_cast<size_t>(r) * n_ + c; }
  size_t Slot(int r, int c) const { return static_cast<size_t>(r) * (n_ + 1) + c; }
  // The first undecided needed cell at or after column c of row r (n_ if none).
  int Find(int r, int c) {
    size_t k = Slot(r, c);
    size_t root = k;
    while (next_[root] != root) root = next_[root];
    while (next_[k] != root) {
      const size_t up = next_[k];
      next_[k] = static_cast<uint32_t>(root);
      k = up;
    }
    return static_cast<int>(root - static_cast<size_t>(r) * (n_ + 1));
  }

  BucketGrid g_;
  int n_, r0_, r1_;
  double margin_x_ = 0, margin_y_ = 0;
  std::vector<char> inside_;
  std::vector<uint32_t> stamp_;
  std::vector<std::vector<double>> rows_;
  std::vector<uint32_t> next_;
  std::vector<char> needed_;
  size_t undecided_ = 0;
};

// Certifies the cells of one band: the cells the segments touch, then the
// translates by the vertices of the other polygon's outer ring, the polygon
// with more vertices first, then the other way round. Translating the larger
// polygon costs more per translate: at most kLargeTranslates of its
// translates, spread evenly along the other ring. At most `budget` visits.
void CertifyBand(CellGrid& grid, const std::vector<const Ring*>& rings_a,
                 const std::vector<const Ring*>& rings_b, std::size_t budget,
                 const Deadline& deadline, const std::vector<OrientedSegment>& segments) {
  for (size_t i = 0; i < segments.size(); ++i) {
    if (i % 4096 == 0 && deadline.Expired()) return;
    grid.Need(segments[i]);
  }
  grid.Link();
  size_t spent = 0;
  uint32_t id = 0;
  auto add_all = [&](const std::vector<const Ring*>& moving, const Ring& by, size_t limit) {
    const size_t step = std::max<size_t>(1, by.size() / limit);
    double bx0 = INFINITY, by0 = INFINITY, bx1 = -INFINITY, by1 = -INFINITY;
    for (const Point2& v : *moving[0]) {
      bx0 = std::min(bx0, v.x);
      by0 = std::min(by0, v.y);
      bx1 = std::max(bx1, v.x);
      by1 = std::max(by1, v.y);
    }
    Point2 last{INFINITY, INFINITY};
    for (size_t k = 0; k < by.size() && spent < budget && grid.undecided() > 0; k += step) {
      const Point2 t = by[k];
      // A translate within a cell of the last one certifies almost the same
      // cells (a finely divided convex ring, such as a disk's, has many).
      if (grid.WithinCell(t, last)) continue;
      // A translate over cells that are all decided cannot help.
      if (!grid.AnyUndecided(bx0 + t.x, by0 + t.y, bx1 + t.x, by1 + t.y)) continue;
      if (deadline.Expired()) return;
      spent += grid.AddTranslate(moving, t, id++);
      last = t;
    }
  };
  const bool a_larger = rings_a[0]->size() >= rings_b[0]->size();
  add_all(a_larger ? rings_a : rings_b, a_larger ? *rings_b[0] : *rings_a[0], kLargeTranslates);
  add_all(a_larger ? rings_b : rings_a, a_larger ? *rings_a[0] : *rings_b[0], SIZE_MAX);
}

}  // namespace

std::size_t PruneInteriorSegments(const std::vector<const Ring*>& rings_a,
                                  const std::vector<const Ring*>& rings_b, std::size_t budget,
                                  const Deadline& deadline, std::vector<OrientedSegment>& segments,
                                  int bands) {
  // Below this the grid costs more than the crossings it would save.
  if (segments.size() < 1024) return 0;
  const int n = std::clamp(
      static_cast<int>(kCellsPerSqrtSegment * std::sqrt(static_cast<double>(segments.size()))), 16,
      8192);
  const Box2 box = SegmentsBox(segments);
  // A flat or unbounded set of segments has no interior to prune.
  if (!(box.x1 > box.x0 && box.y1 > box.y0 && std::isfinite(box.x1 - box.x0) &&
        std::isfinite(box.y1 - box.y0))) {
    return 0;
  }
  const BucketGrid g = BucketGrid::Over(box, n, n);
  bands = std::clamp(bands, 1, n);
  std::vector<CellGrid> grids;
  grids.reserve(bands);
  for (int k = 0; k < bands; ++k) grids.emplace_back(g, n * k / bands, n * (k + 1) / bands);
  ParallelRanges(grids.size(), bands, 1, [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      CertifyBand(grids[k], rings_a, rings_b, budget / bands, deadline, segments);
    }
  });
  if (deadline.Expired()) return 0;

  // A segment is interior when every cell it touches, in every band, is.
  std::vector<char> interior(segments.size(), 0);
  std::atomic<bool> expired = false;
  ParallelRanges(segments.size(), bands, 4096, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      // Past the deadline keep the rest: the caller stops.
      if ((i - begin) % 4096 == 0 && deadline.Expired()) expired = true;
      if (expired) return;
      const Point2 a = segments[i].from.Rounded(), b = segments[i].to.Rounded();
      interior[i] = std::all_of(grids.begin(), grids.end(), [&](const CellGrid& grid) {
        return grid.ForCells(a, b, [&](size_t cell) { return grid.Inside(cell); });
      });
    }
  });
  const size_t before = segments.size();
  size_t kept = 0;
  for (size_t i = 0; i < before; ++i) {
    if (!interior[i]) segments[kept++] = segments[i];
  }
  segments.resize(kept);
  return before - kept;
}

}  // namespace cspace::geometry::internal
