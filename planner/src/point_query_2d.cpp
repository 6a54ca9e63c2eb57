#include "cspace/planner/point_query_2d.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/predicates_2d.h"
#include "parallel_ranges.h"

namespace cspace::planner {
namespace {

using geometry::Point2;

// A piece of a boundary ring: a segment from a to b, or (arc) the arc about
// centre of radius r from angle start by sweep, from a to b.
struct Edge {
  Point2 a, b;
  int prev, next;  // the neighbouring edges of the ring
  int polygon;     // index into the polygon set
  bool arc = false;
  Point2 centre{0, 0};
  double r = 0, start = 0, sweep = 0;
};

constexpr double kTwoPi = 2 * std::numbers::pi;

// Where angle `at` lies along an arc's sweep, as a fraction in [0, 1], or -1
// outside it.
double ArcFraction(const Edge& e, double at) {
  double turn = (at - e.start) / (e.sweep > 0 ? 1 : -1);
  turn -= kTwoPi * std::floor(turn / kTwoPi);
  const double span = std::fabs(e.sweep);
  if (span >= kTwoPi) return turn / kTwoPi;
  return turn <= span ? turn / span : -1;
}

double SegmentDistance2(const Point2& p, const Point2& a, const Point2& b, double* t_out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double qx = a.x + t * dx - p.x, qy = a.y + t * dy - p.y;
  *t_out = t;
  return qx * qx + qy * qy;
}

// Squared distance from p to the piece, and where its nearest point is (t in
// [0, 1]; 0 and 1 its ends).
double PieceDistance2(const Point2& p, const Edge& e, double* t_out) {
  if (!e.arc) return SegmentDistance2(p, e.a, e.b, t_out);
  const double dx = p.x - e.centre.x, dy = p.y - e.centre.y;
  const double t = dx == 0 && dy == 0 ? 0.0 : ArcFraction(e, std::atan2(dy, dx));
  if (t >= 0) {
    const double d = std::hypot(dx, dy) - e.r;
    *t_out = std::clamp(t, 0.0, 1.0);
    return d * d;
  }
  const double da = (p.x - e.a.x) * (p.x - e.a.x) + (p.y - e.a.y) * (p.y - e.a.y);
  const double db = (p.x - e.b.x) * (p.x - e.b.x) + (p.y - e.b.y) * (p.y - e.b.y);
  *t_out = da <= db ? 0.0 : 1.0;
  return std::min(da, db);
}

// The direction of travel along a piece at its start (t = 0) or end (t = 1).
geometry::Vector2 Tangent(const Edge& e, double t) {
  if (!e.arc) return e.b - e.a;
  const double at = e.start + e.sweep * t, s = e.sweep > 0 ? 1.0 : -1.0;
  return {-s * std::sin(at), s * std::cos(at)};
}

// Crossings of the ray from p towards +x with a ring of pieces, for the
// even-odd rule: a segment counts when it spans p.y half-open (the lower end
// in, the upper out); an arc is cut at the circle's top and bottom into parts
// monotone in y, each counted the same way at its crossing on the circle.
int RayCrossings(const Point2& p, const std::vector<Edge>& edges, int first, int count) {
  int crossings = 0;
  auto segment = [&](Point2 a, Point2 b) {
    if ((a.y <= p.y) == (b.y <= p.y)) return;
    const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
    crossings += x > p.x;
  };
  for (int i = first; i < first + count; ++i) {
    const Edge& e = edges[i];
    if (!e.arc) {
      segment(e.a, e.b);
      continue;
    }
    // Parts between the angles where y turns (pi/2 + k pi) inside the sweep.
    const double lo = std::min(e.start, e.start + e.sweep),
                 hi = std::max(e.start, e.start + e.sweep);
    std::vector<double> cuts = {lo};
    for (double k = std::ceil((lo - std::numbers::pi / 2) / std::numbers::pi);
         std::numbers::pi / 2 + k * std::numbers::pi < hi; ++k) {
      cuts.push_back(std::numbers::pi / 2 + k * std::numbers::pi);
    }
    cuts.push_back(hi);
    for (std::size_t k = 1; k < cuts.size(); ++k) {
      const Point2 a{e.centre.x + e.r * std::cos(cuts[k - 1]),
                     e.centre.y + e.r * std::sin(cuts[k - 1])};
      const Point2 b{e.centre.x + e.r * std::cos(cuts[k]), e.centre.y + e.r * std::sin(cuts[k])};
      if ((a.y <= p.y) == (b.y <= p.y)) continue;
      // The part is monotone in y: its crossing is on the side of the
      // circle the part's middle lies on.
      const double mid = (cuts[k - 1] + cuts[k]) / 2;
      const double h =
          std::sqrt(std::max(0.0, e.r * e.r - (p.y - e.centre.y) * (p.y - e.centre.y)));
      const double x = e.centre.x + (std::cos(mid) >= 0 ? h : -h);
      crossings += x > p.x;
    }
  }
  return crossings;
}

// Points farther than this from the C-space's centre are answered without
// the k-d tree: their squared distances would pass 1e300.
constexpr double kFar = 1e150;

}  // namespace

struct ClearanceIndex2d::Impl {
  geometry::PolygonSet polygons;  // when built from polygons
  // When built from rings of pieces: each polygon's rings, as (first edge,
  // edge count).
  std::vector<std::vector<std::pair<int, int>>> curved_rings;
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

  void AddCurvedRing(const geometry::CurvedRing& ring, int polygon) {
    const int first = static_cast<int>(edges.size()), n = static_cast<int>(ring.size());
    for (int i = 0; i < n; ++i) {
      const geometry::CurvePiece& piece = ring[i];
      CSPACE_ASSERT(piece.kind != geometry::CurvePiece::Kind::kBSpline);
      Edge e{piece.a, piece.b, first + (i + n - 1) % n, first + (i + 1) % n, polygon};
      if (piece.kind == geometry::CurvePiece::Kind::kArc) {
        e.arc = true;
        e.centre = piece.center, e.r = piece.radius, e.start = piece.start, e.sweep = piece.sweep;
        e.a = geometry::PieceStart(piece), e.b = geometry::PieceEnd(piece);
      }
      edges.push_back(e);
    }
    curved_rings[polygon].push_back({first, n});
  }

  // Side of p against the nearest feature of edge e (its interior when t in
  // (0, 1), else the shared vertex with its neighbour edge): exact for
  // segments; for an arc's interior the side of its circle, at a vertex the
  // sides of the two pieces' tangents there. Interior of the set is left of
  // every directed edge (outer rings CCW, holes CW).
  bool InsideBy(int e, double t, const Point2& p) const {
    const Edge& E = edges[e];
    if (t > 0 && t < 1) {
      if (!E.arc) return geometry::Orientation(E.a, E.b, p) >= 0;
      const double d = std::hypot(p.x - E.centre.x, p.y - E.centre.y);
      return E.sweep > 0 ? d <= E.r : d >= E.r;
    }
    // Vertex v = E.a (t == 0) or E.b (t == 1): incoming edge u -> v, outgoing v -> w.
    const Edge& in = t <= 0 ? edges[E.prev] : E;
    const Edge& out = t <= 0 ? E : edges[E.next];
    const Point2 v = in.b;
    if (!in.arc && !out.arc) {
      const Point2 u = in.a, w = out.b;
      const bool convex = geometry::Orientation(u, v, w) > 0;
      const bool left_in = geometry::Orientation(u, v, p) >= 0;
      const bool left_out = geometry::Orientation(v, w, p) >= 0;
      return convex ? (left_in && left_out) : (left_in || left_out);
    }
    const geometry::Vector2 ti = Tangent(in, 1), to = Tangent(out, 0), q = p - v;
    const bool convex = ti.x * to.y - ti.y * to.x > 0;
    const bool left_in = ti.x * q.y - ti.y * q.x >= 0;
    const bool left_out = to.x * q.y - to.y * q.x >= 0;
    return convex ? (left_in && left_out) : (left_in || left_out);
  }
  bool InsideExact(const Point2& p, int polygon) const {
    if (!curved_rings.empty()) {
      int crossings = 0;
      for (const auto& [first, count] : curved_rings[polygon]) {
        crossings += RayCrossings(p, edges, first, count);
      }
      return crossings % 2 == 1;
    }
    const auto& poly = polygons[polygon];
    if (geometry::LocatePoint(p, poly.outer) == geometry::PointLocation::kOutside) return false;
    for (const auto& hole : poly.holes) {
      if (geometry::LocatePoint(p, hole) == geometry::PointLocation::kInside) return false;
    }
    return true;
  }
  void BuildIndex();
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
  m.BuildIndex();
}

ClearanceIndex2d::ClearanceIndex2d(const std::vector<geometry::CurvedPolygon2>& cspace)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.curved_rings.resize(cspace.size());
  for (std::size_t p = 0; p < cspace.size(); ++p) {
    m.AddCurvedRing(cspace[p].outer, static_cast<int>(p));
    for (const auto& hole : cspace[p].holes) m.AddCurvedRing(hole, static_cast<int>(p));
  }
  m.BuildIndex();
}

void ClearanceIndex2d::Impl::BuildIndex() {
  Impl& m = *this;
  if (m.edges.empty()) return;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Edge& e : m.edges) {
    const double grow = e.arc ? e.r : 0;  // an arc within its circle's box
    const Point2 c = e.arc ? e.centre : e.a;
    x0 = std::min(x0, c.x - grow), y0 = std::min(y0, c.y - grow);
    x1 = std::max(x1, c.x + grow), y1 = std::max(y1, c.y + grow);
  }
  m.centre = {x0 / 2 + x1 / 2, y0 / 2 + y1 / 2};
  auto length = [](const Edge& e) {
    return e.arc ? e.r * std::fabs(e.sweep) : std::hypot(e.b.x - e.a.x, e.b.y - e.a.y);
  };
  double total = 0;
  for (const Edge& e : m.edges) total += length(e);
  m.h = std::max(total / m.edges.size(), 1e-300);
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const Edge& E = m.edges[e];
    const int pieces = std::max(1, static_cast<int>(std::ceil(length(E) / m.h)));
    for (int k = 0; k <= pieces; ++k) {
      const double t = double(k) / pieces;
      Point2 q{E.a.x + t * (E.b.x - E.a.x), E.a.y + t * (E.b.y - E.a.y)};
      if (E.arc) {
        const double at = E.start + t * E.sweep;
        q = {E.centre.x + E.r * std::cos(at), E.centre.y + E.r * std::sin(at)};
      }
      m.coords.push_back(q.x - m.centre.x);
      m.coords.push_back(q.y - m.centre.y);
      m.sample_edge.push_back(static_cast<int>(e));
    }
  }
  // The largest gap between consecutive samples of an edge (along it) is at
  // most h.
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
      const double d2 = PieceDistance2(p, edges[e], &t);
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
