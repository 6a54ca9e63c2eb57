#include "segment_arrangement_2d.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/index_math.h"
#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry::internal {
namespace {

constexpr double kU = 0x1p-53;
constexpr double kInf = std::numeric_limits<double>::infinity();

class UnionFind {
 public:
  int Add() {
    parent_.push_back(static_cast<int>(parent_.size()));
    return parent_.back();
  }
  int Find(int v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  void Unite(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  size_t size() const { return parent_.size(); }

 private:
  std::vector<int> parent_;
};

// A point where segment s is split, strictly inside s: either an input point
// (an endpoint of another segment) or the crossing with segment `other`.
struct Split {
  int vertex;
  int other;  // -1 for an input point
  SumPoint point;
  double t;    // approximate parameter along s
  double err;  // |t - exact t| <= err
};

// Exact parameter of a split along s = (a, b) as the fraction num / den.
void ExactT(const OrientedSegment& s, const OrientedSegment* other, const SumPoint& p, bool use_x,
            CGAL::Mpzf& num, CGAL::Mpzf& den) {
  const SumPoint& a = s.from;
  const SumPoint& b = s.to;
  if (other == nullptr) {
    num = use_x ? ExactX(p) - ExactX(a) : ExactY(p) - ExactY(a);
    den = use_x ? ExactX(b) - ExactX(a) : ExactY(b) - ExactY(a);
    return;
  }
  const SumPoint& c = other->from;
  const SumPoint& d = other->to;
  const CGAL::Mpzf ax = ExactX(a), ay = ExactY(a);
  const CGAL::Mpzf dx2 = ExactX(d) - ExactX(c), dy2 = ExactY(d) - ExactY(c);
  num = (ExactX(c) - ax) * dy2 - (ExactY(c) - ay) * dx2;
  den = (ExactX(b) - ax) * dy2 - (ExactY(b) - ay) * dx2;
}

// Sum of the tails of a segment's endpoints: how far its rounded
// coordinates may be from the exact ones, in total.
double Tails(const OrientedSegment& s) {
  return std::fabs(s.from.xl) + std::fabs(s.from.yl) + std::fabs(s.to.xl) + std::fabs(s.to.yl);
}

// t of the crossing of s = (a,b) with (c,d) and a bound on its error
// (Shewchuk-style bounds on the two determinants; t lies in (0, 1)).
void ApproxCrossingT(const OrientedSegment& s, const OrientedSegment& o, double& t, double& err) {
  const SumPoint &a = s.from, &b = s.to, &c = o.from, &d = o.to;
  const double dx1 = b.x - a.x, dy1 = b.y - a.y, dx2 = d.x - c.x, dy2 = d.y - c.y;
  const double ex = c.x - a.x, ey = c.y - a.y;
  const double l1 = dx1 * dy2, r1 = dy1 * dx2, l2 = ex * dy2, r2 = ey * dx2;
  const double den = l1 - r1, num = l2 - r2;
  const double bound = detail::kTwoProductErrorBound;
  // Tails shift each difference by at most ts (segment s) or to (segment o).
  const double ts = Tails(s), to = Tails(o);
  const double tail_den = 1.01 * (ts * (std::fabs(dx2) + std::fabs(dy2)) +
                                  to * (std::fabs(dx1) + std::fabs(dy1)) + 2 * ts * to);
  const double tail_num = 1.01 * ((ts + to) * (std::fabs(dx2) + std::fabs(dy2)) +
                                  to * (std::fabs(ex) + std::fabs(ey)) + 2 * (ts + to) * to);
  const double e_den = bound * (std::fabs(l1) + std::fabs(r1)) + tail_den + detail::kUnderflowGuard;
  const double e_num = bound * (std::fabs(l2) + std::fabs(r2)) + tail_num + detail::kUnderflowGuard;
  t = num / den;
  if (!(e_den < 0.25 * std::fabs(den)) || !std::isfinite(t)) {
    t = std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0);
    err = kInf;
    return;
  }
  err = (e_num + e_den) / (0.75 * std::fabs(den)) + 4 * kU;
}

struct SplitOrder {
  const OrientedSegment* s;
  const std::vector<OrientedSegment>* all;
  bool use_x;
  // <0, 0, >0 as split p lies before, at, after q along s.
  int Compare(const Split& p, const Split& q) const {
    if (p.t + p.err < q.t - q.err) return -1;
    if (q.t + q.err < p.t - p.err) return 1;
    if (p.other < 0 && q.other < 0) {
      if (p.point == q.point) return 0;
      const int pq = use_x ? CompareX(p.point, q.point) : CompareY(p.point, q.point);
      const int ab = use_x ? CompareX(s->from, s->to) : CompareY(s->from, s->to);
      return pq == ab ? -1 : 1;
    }
    CGAL::Mpzf pn, pd, qn, qd;
    ExactT(*s, p.other < 0 ? nullptr : &(*all)[p.other], p.point, use_x, pn, pd);
    ExactT(*s, q.other < 0 ? nullptr : &(*all)[q.other], q.point, use_x, qn, qd);
    return CGAL::sign(pn * qd - qn * pd) * CGAL::sign(pd) * CGAL::sign(qd);
  }
  bool operator()(const Split& p, const Split& q) const { return Compare(p, q) < 0; }
};

// The broad-phase grid: about 1.5 sqrt(N) cells per side over the segments' box.
BucketGrid MakeGrid(const std::vector<OrientedSegment>& segs) {
  const int n =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(segs.size())) * 1.5), 1, 4096);
  return BucketGrid::Over(SegmentsBox(segs), n, n);
}

Error Cancelled() {
  return Error{Status::kCancelled, "the deadline passed while computing the arrangement", {}};
}

// Calls visit(i, j), i < j, once for every pair of segments that share a grid
// cell; a per-segment mark deduplicates pairs that share several cells. An
// error past `limit` pairs or the deadline.
template <class Visit>
std::optional<Error> ForEachCandidatePair(const std::vector<OrientedSegment>& segs, size_t limit,
                                          const Deadline& deadline, Visit visit) {
  const BucketGrid g = MakeGrid(segs);
  const size_t n = segs.size();
  // (cell, segment) in segment order: segment i's cells are
  // entries[seg_first[i] .. seg_first[i + 1]). Column bounds and y-ranges
  // are rounded, so both are widened by a margin far above that rounding (in
  // x too: clipping a steep segment to a column bound off by an ulp would cut
  // a long piece of its y-range): the grid only needs to be conservative, the
  // pair test is exact.
  std::vector<std::pair<uint32_t, uint32_t>> entries;
  std::vector<uint32_t> seg_first(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    g.ForCellsNear(
        segs[i].from.Rounded(), segs[i].to.Rounded(), 1e-7 * g.cw, 1e-7 * g.ch, [&](int c, int r) {
          entries.push_back({static_cast<uint32_t>(g.Cell(c, r)), static_cast<uint32_t>(i)});
          return true;
        });
    seg_first[i + 1] = static_cast<uint32_t>(entries.size());
  }
  const CellBuckets buckets(g.Cells(), entries);
  std::vector<uint32_t> mark(n, UINT32_MAX);
  size_t visited = 0;
  for (size_t i = 0; i < n; ++i) {
    for (uint32_t k = seg_first[i]; k < seg_first[i + 1]; ++k) {
      for (const uint32_t j : buckets.Items(entries[k].first)) {
        if (j <= i || mark[j] == i) continue;
        mark[j] = static_cast<uint32_t>(i);
        visit(i, j);
        if ((++visited & 0xfffff) == 0) {
          if (visited > limit) {
            return Error{Status::kLimitExceeded,
                         "the convolution arrangement has more than " + std::to_string(limit) +
                             " candidate segment pairs",
                         {},
                         Limit::kCandidatePairs};
          }
          if (deadline.Expired()) return Cancelled();
        }
      }
    }
  }
  return std::nullopt;
}

bool BoxesOverlap(const OrientedSegment& s, const OrientedSegment& o) {
  return std::max(std::min(s.from.x, s.to.x), std::min(o.from.x, o.to.x)) <=
             std::min(std::max(s.from.x, s.to.x), std::max(o.from.x, o.to.x)) &&
         std::max(std::min(s.from.y, s.to.y), std::min(o.from.y, o.to.y)) <=
             std::min(std::max(s.from.y, s.to.y), std::max(o.from.y, o.to.y));
}

bool UseX(const OrientedSegment& s) {
  return std::fabs(s.to.x - s.from.x) >= std::fabs(s.to.y - s.from.y);
}

double PointT(const OrientedSegment& s, const SumPoint& p) {
  return UseX(s) ? (p.x - s.from.x) / (s.to.x - s.from.x) : (p.y - s.from.y) / (s.to.y - s.from.y);
}

// A bound on |PointT - exact t| for p on s: rounding, plus the tails over
// the segment's extent along the axis.
double PointTError(const OrientedSegment& s, const SumPoint& p) {
  const double extent = UseX(s) ? std::fabs(s.to.x - s.from.x) : std::fabs(s.to.y - s.from.y);
  const double tails = Tails(s) + std::fabs(p.xl) + std::fabs(p.yl);
  return 8 * kU + 2.02 * tails / extent;
}

// Working memory, as measured on a 4M-crossing arrangement with some slack for
// the vectors' growth. A segment: its endpoints' ids and split list, an
// endpoint vertex (coordinates, exact value, witness, error, map entry) and
// an edge. A crossing: its vertex, two splits and two more edges.
constexpr std::size_t kBytesPerSegment = 192;
constexpr std::size_t kBytesPerCrossing = 320;
constexpr std::size_t kCrossingChunk = std::size_t{1} << 16;

}  // namespace

Result<Arrangement> BuildArrangement(const std::vector<OrientedSegment>& segs,
                                     const ArrangementOptions& options) {
  if (auto refused = TakeMemory(options.memory, segs.size() * kBytesPerSegment, options.deadline)) {
    return *refused;
  }
  Arrangement arr;
  UnionFind uf;
  std::vector<Point2> coords;
  std::vector<char> exact;
  std::vector<VertexWitness> witness;
  std::vector<double> coord_error;
  std::vector<SumPoint> exact_coords;
  std::unordered_map<SumPoint, int, SumPointHash> endpoint_ids;
  auto endpoint = [&](const SumPoint& p) {
    auto [it, inserted] = endpoint_ids.try_emplace(p, 0);
    if (inserted) {
      it->second = uf.Add();
      coords.push_back(p.Rounded());
      exact_coords.push_back(p);
      exact.push_back(1);
      witness.push_back({});
      coord_error.push_back(std::max(std::fabs(p.xl), std::fabs(p.yl)));
    }
    return it->second;
  };
  std::vector<int> from_id(segs.size()), to_id(segs.size());
  for (size_t i = 0; i < segs.size(); ++i) {
    CSPACE_ASSERT(!(segs[i].from == segs[i].to));
    from_id[i] = endpoint(segs[i].from);
    to_id[i] = endpoint(segs[i].to);
  }

  std::vector<std::vector<Split>> splits(segs.size());
  // An endpoint of `o` strictly inside s splits s there.
  auto split_at_endpoints = [&](size_t s, size_t o) {
    for (int k = 0; k < 2; ++k) {
      const SumPoint& p = k == 0 ? segs[o].from : segs[o].to;
      if (p == segs[s].from || p == segs[s].to || !OnSegment(p, segs[s].from, segs[s].to)) continue;
      splits[s].push_back(
          {k == 0 ? from_id[o] : to_id[o], -1, p, PointT(segs[s], p), PointTError(segs[s], p)});
    }
  };
  bool too_many = false;
  std::optional<Error> refused;
  auto test_pair = [&](size_t i, size_t j) {
    if (too_many || refused) return;
    const OrientedSegment& s = segs[i];
    const OrientedSegment& o = segs[j];
    if (!BoxesOverlap(s, o)) return;
    const SegmentContact contact = ClassifySegments(s.from, s.to, o.from, o.to);
    if (contact == SegmentContact::kNone) return;
    ++arr.crossings;
    if (arr.crossings > options.max_crossings) too_many = true;
    if ((arr.crossings & (kCrossingChunk - 1)) == 0) {
      refused = TakeMemory(options.memory, kCrossingChunk * kBytesPerCrossing, options.deadline);
    }
    if (contact != SegmentContact::kCross) {
      split_at_endpoints(i, j);
      split_at_endpoints(j, i);
      return;
    }
    Split si{uf.Add(), static_cast<int>(j), {}, 0, 0}, sj{si.vertex, static_cast<int>(i), {}, 0, 0};
    ApproxCrossingT(s, o, si.t, si.err);
    ApproxCrossingT(o, s, sj.t, sj.err);
    const double dx = s.to.x - s.from.x, dy = s.to.y - s.from.y;
    const Point2 c{s.from.x + si.t * dx, s.from.y + si.t * dy};
    coords.push_back(c);
    exact_coords.push_back({});
    exact.push_back(0);
    witness.push_back({static_cast<int>(i), static_cast<int>(j)});
    coord_error.push_back(si.err * (std::fabs(dx) + std::fabs(dy)) * (1 + 4 * kU) + 2 * Tails(s) +
                          4 * kU *
                              (std::fabs(c.x) + std::fabs(c.y) + std::fabs(dx) + std::fabs(dy)));
    splits[i].push_back(si);
    splits[j].push_back(sj);
  };
  if (auto error =
          ForEachCandidatePair(segs, options.max_candidate_pairs, options.deadline, test_pair)) {
    return *error;
  }
  if (refused) return *refused;
  if (too_many) {
    return Error{Status::kLimitExceeded,
                 "the convolution arrangement has more than " +
                     std::to_string(options.max_crossings) + " crossings",
                 {},
                 Limit::kCrossings};
  }
  if (options.deadline.Expired()) return Cancelled();

  // Order the splits along each segment; equal points are one vertex.
  for (size_t i = 0; i < segs.size(); ++i) {
    auto& list = splits[i];
    if (list.empty()) continue;
    const SplitOrder order{&segs[i], &segs, UseX(segs[i])};
    std::sort(list.begin(), list.end(), order);
    for (size_t k = 1; k < list.size(); ++k) {
      if (order.Compare(list[k - 1], list[k]) == 0) uf.Unite(list[k - 1].vertex, list[k].vertex);
    }
  }

  // Compact the vertex ids; an exact coordinate wins over a rounded one.
  std::vector<int> compact(uf.size(), -1);
  for (size_t v = 0; v < uf.size(); ++v) {
    const int root = uf.Find(static_cast<int>(v));
    if (compact[root] < 0) {
      compact[root] = static_cast<int>(arr.vertices.size());
      arr.vertices.push_back(coords[root]);
      arr.exact_point.push_back(exact_coords[root]);
      arr.exact.push_back(exact[root]);
      arr.witness.push_back(witness[root]);
      arr.error.push_back(coord_error[root]);
    } else if (exact[v] && !arr.exact[compact[root]]) {
      arr.vertices[compact[root]] = coords[v];
      arr.exact_point[compact[root]] = exact_coords[v];
      arr.exact[compact[root]] = 1;
      arr.witness[compact[root]] = {};
      arr.error[compact[root]] = 0.0;
    }
  }
  auto id = [&](int v) { return compact[uf.Find(v)]; };

  std::unordered_map<uint64_t, int> edge_index;
  auto add_piece = [&](int u, int v, int segment) {
    if (u == v) return;
    const bool along = u < v;
    const int lo = std::min(u, v), hi = std::max(u, v);
    const uint64_t key = uint64_t(uint32_t(lo)) << 32 | uint32_t(hi);
    auto [it, inserted] = edge_index.try_emplace(key, static_cast<int>(arr.edges.size()));
    if (inserted) arr.edges.push_back({lo, hi, 0, 0, segment, along});
    ++(along ? arr.edges[it->second].forward : arr.edges[it->second].backward);
  };
  for (size_t i = 0; i < segs.size(); ++i) {
    int prev = id(from_id[i]);
    for (const Split& sp : splits[i]) {
      const int v = id(sp.vertex);
      if (v == prev) continue;
      add_piece(prev, v, static_cast<int>(i));
      prev = v;
    }
    add_piece(prev, id(to_id[i]), static_cast<int>(i));
  }
  return arr;
}

}  // namespace cspace::geometry::internal
