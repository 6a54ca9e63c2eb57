#include "cspace/planner/point_query_2d.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>

#include "cspace/geometry/predicates_2d.h"
#include "parallel_ranges.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

struct Edge {
  Point2 a, b;
  int prev, next;  // the neighbouring edges of the ring
  int polygon;     // index into the polygon set
};

double SegmentDistance2(const Point2& p, const Point2& a, const Point2& b, double* t_out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double qx = a.x + t * dx - p.x, qy = a.y + t * dy - p.y;
  *t_out = t;
  return qx * qx + qy * qy;
}

// Points farther than this from the C-space's centre are answered without
// the k-d tree: their squared distances would pass 1e300.
constexpr double kFar = 1e150;

}  // namespace

struct ClearanceIndex2d::Impl {
  const geometry::PolygonSet* set = nullptr;
  geometry::PolygonSet polygons;
  std::vector<Edge> edges;
  std::vector<double> coords;  // samples relative to `centre`, x y interleaved
  std::vector<int> sample_edge;
  Point2 centre{0, 0};  // of the edges' bounding box
  double h = 1.0;
  std::unique_ptr<flann::Index<flann::L2_Simple<double>>> index;

  void AddRing(const geometry::Ring& ring, int polygon) {
    const int first = static_cast<int>(edges.size()), n = static_cast<int>(ring.size());
    for (int i = 0; i < n; ++i) {
      edges.push_back(
          {ring[i], ring[(i + 1) % n], first + (i + n - 1) % n, first + (i + 1) % n, polygon});
    }
  }

  // Exact side of p against the nearest feature of edge e (its interior when
  // t in (0, 1), else the shared vertex with its neighbour edge). Interior of
  // the set is left of every directed edge (outer rings CCW, holes CW).
  bool InsideBy(int e, double t, const Point2& p) const {
    const Edge& E = edges[e];
    if (t > 0 && t < 1) return geometry::Orientation(E.a, E.b, p) >= 0;
    // Vertex v = E.a (t == 0) or E.b (t == 1): incoming edge u -> v, outgoing v -> w.
    const Edge& in = t <= 0 ? edges[E.prev] : E;
    const Point2 u = in.a, v = in.b;
    const Point2 w = t <= 0 ? E.b : edges[E.next].b;
    const bool convex = geometry::Orientation(u, v, w) > 0;
    const bool left_in = geometry::Orientation(u, v, p) >= 0;
    const bool left_out = geometry::Orientation(v, w, p) >= 0;
    return convex ? (left_in && left_out) : (left_in || left_out);
  }
  bool InsideExact(const Point2& p, int polygon) const {
    const auto& poly = polygons[polygon];
    if (geometry::LocatePoint(p, poly.outer) == geometry::PointLocation::kOutside) return false;
    for (const auto& hole : poly.holes) {
      if (geometry::LocatePoint(p, hole) == geometry::PointLocation::kInside) return false;
    }
    return true;
  }
  void QueryRange(std::span<const Point2> points, std::size_t begin, std::size_t end,
                  std::vector<char>& inside, std::vector<double>& distance) const;
};

ClearanceIndex2d::ClearanceIndex2d(const geometry::PolygonSet& cspace)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.polygons = cspace;
  for (std::size_t p = 0; p < cspace.size(); ++p) {
    m.AddRing(cspace[p].outer, static_cast<int>(p));
    for (const auto& hole : cspace[p].holes) m.AddRing(hole, static_cast<int>(p));
  }
  if (m.edges.empty()) return;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Edge& e : m.edges) {
    x0 = std::min(x0, e.a.x), y0 = std::min(y0, e.a.y);
    x1 = std::max(x1, e.a.x), y1 = std::max(y1, e.a.y);
  }
  m.centre = {x0 / 2 + x1 / 2, y0 / 2 + y1 / 2};
  double total = 0;
  for (const Edge& e : m.edges) total += std::hypot(e.b.x - e.a.x, e.b.y - e.a.y);
  m.h = std::max(total / m.edges.size(), 1e-300);
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const Edge& E = m.edges[e];
    const double len = std::hypot(E.b.x - E.a.x, E.b.y - E.a.y);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / m.h)));
    for (int k = 0; k <= pieces; ++k) {
      const double t = double(k) / pieces;
      m.coords.push_back(E.a.x + t * (E.b.x - E.a.x) - m.centre.x);
      m.coords.push_back(E.a.y + t * (E.b.y - E.a.y) - m.centre.y);
      m.sample_edge.push_back(static_cast<int>(e));
    }
  }
  // The largest gap between consecutive samples of an edge is at most h.
  flann::Matrix<double> data(m.coords.data(), m.sample_edge.size(), 2);
  m.index = std::make_unique<flann::Index<flann::L2_Simple<double>>>(
      data, flann::KDTreeSingleIndexParams(10));
  m.index->buildIndex();
}

ClearanceIndex2d::~ClearanceIndex2d() = default;

std::size_t ClearanceIndex2d::Samples() const { return impl_->sample_edge.size(); }
std::size_t ClearanceIndex2d::Edges() const { return impl_->edges.size(); }

void ClearanceIndex2d::Impl::QueryRange(std::span<const Point2> points, std::size_t begin,
                                        std::size_t end, std::vector<char>& inside,
                                        std::vector<double>& distance) const {
  constexpr std::size_t kK = 16;
  const std::size_t k = std::min(kK, sample_edge.size());
  std::size_t idx[kK];
  double d2s[kK];
  std::vector<std::vector<std::size_t>> r_idx;
  std::vector<std::vector<double>> r_d2;
  std::vector<int> seen;
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.0f, false);
  for (std::size_t i = begin; i < end; ++i) {
    const Point2 p = points[i];
    // The k-d tree holds samples relative to the centre, so squared distances
    // stay finite for every point within kFar of it. Farther points are
    // outside, and their distance to every boundary point agrees with the
    // distance to the centre to far below an ulp (the C-space spans at most
    // ~1e101, coordinates being limited to 1e100).
    Point2 local{p.x - centre.x, p.y - centre.y};
    const double from_centre = std::hypot(local.x, local.y);
    if (!(from_centre <= kFar)) {
      inside[i] = 0;
      distance[i] = from_centre;
      continue;
    }
    flann::Matrix<double> q(&local.x, 1, 2);
    flann::Matrix<std::size_t> mi(idx, 1, k);
    flann::Matrix<double> md(d2s, 1, k);
    index->knnSearch(q, mi, md, k, params);
    double best = INFINITY, best_t = 0;
    int best_e = -1, tie_e = -1;
    double tie_t = 0;
    seen.clear();
    auto consider = [&](int e) {
      if (std::find(seen.begin(), seen.end(), e) != seen.end()) return;
      seen.push_back(e);
      double t;
      const double d2 = SegmentDistance2(p, edges[e].a, edges[e].b, &t);
      if (d2 < best) {
        if (best_e >= 0 && best <= d2 * (1 + 1e-9)) {
          tie_e = best_e, tie_t = best_t;
        } else {
          tie_e = -1;
        }
        best = d2, best_e = e, best_t = t;
      } else if (d2 <= best * (1 + 1e-9)) {
        tie_e = e, tie_t = t;
      }
    };
    for (std::size_t j = 0; j < k; ++j) consider(sample_edge[idx[j]]);
    // The nearest boundary point lies within h/2 of a sample of its edge.
    const double reach = std::sqrt(best) + 0.5 * h;
    if (k == kK && d2s[k - 1] < reach * reach) {
      // flann takes the squared radius as a float: widen it past that rounding.
      const float r2 = static_cast<float>(reach * reach * (1 + 1e-6)) * (1 + 1e-6f);
      index->radiusSearch(q, r_idx, r_d2, r2, params);
      for (std::size_t s : r_idx[0]) consider(sample_edge[s]);
    }
    if (best_e < 0) {  // unreachable within kFar; never index edges[-1]
      inside[i] = 0;
      distance[i] = from_centre;
      continue;
    }
    distance[i] = std::sqrt(best);
    if (best == 0) {
      inside[i] = 1;
      continue;
    }
    bool in = InsideBy(best_e, best_t, p);
    // Two features at (nearly) the same distance that disagree: decide exactly.
    if (tie_e >= 0 && edges[tie_e].prev != best_e && edges[tie_e].next != best_e &&
        InsideBy(tie_e, tie_t, p) != in) {
      in = InsideExact(p, edges[best_e].polygon) || InsideExact(p, edges[tie_e].polygon);
    }
    inside[i] = in;
  }
}

void ClearanceIndex2d::Query(std::span<const Point2> points, std::vector<char>& inside,
                             std::vector<double>& distance, int threads) const {
  inside.assign(points.size(), 0);
  distance.assign(points.size(), INFINITY);
  if (impl_->edges.empty()) return;
  detail::ParallelRanges(points.size(), threads, 4096, [&](std::size_t b, std::size_t e) {
    impl_->QueryRange(points, b, e, inside, distance);
  });
}

}  // namespace cspace::planner
