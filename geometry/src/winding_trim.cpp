#include "winding_trim.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Mpzf.h>
#include <mpfr.h>

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/ring_cleanup_2d.h"

namespace cspace::geometry::internal {
namespace {

// Half-edges: 2e runs from -> to of edge e, 2e+1 the reverse.
class HalfEdges {
 public:
  HalfEdges(const Arrangement& arr, const std::vector<OrientedSegment>& segs)
      : arr_(arr), segs_(segs) {
    const size_t nv = arr.vertices.size();
    first_.assign(nv + 1, 0);
    for (const ArrangementEdge& e : arr.edges) {
      ++first_[e.from + 1];
      ++first_[e.to + 1];
    }
    std::partial_sum(first_.begin(), first_.end(), first_.begin());
    out_.resize(2 * arr.edges.size());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (size_t e = 0; e < arr.edges.size(); ++e) {
      out_[fill[arr.edges[e].from]++] = static_cast<int>(2 * e);
      out_[fill[arr.edges[e].to]++] = static_cast<int>(2 * e + 1);
    }
    pos_.resize(out_.size());
    for (size_t v = 0; v < nv; ++v) {
      std::sort(out_.begin() + first_[v], out_.begin() + first_[v + 1],
                [&](int a, int b) { return CompareDirections(a, b) < 0; });
      for (int k = first_[v]; k < first_[v + 1]; ++k) pos_[out_[k]] = k;
    }
  }

  int Origin(int h) const {
    const auto& e = arr_.edges[h / 2];
    return h % 2 == 0 ? e.from : e.to;
  }
  int Dest(int h) const { return Origin(h ^ 1); }
  int Weight(int h) const {
    return h % 2 == 0 ? arr_.edges[h / 2].weight() : -arr_.edges[h / 2].weight();
  }
  // Input segments covering h in its own direction.
  int Along(int h) const {
    return h % 2 == 0 ? arr_.edges[h / 2].forward : arr_.edges[h / 2].backward;
  }
  size_t size() const { return out_.size(); }

  // The direction of h as a pair of input points.
  void Direction(int h, SumPoint& p, SumPoint& q) const {
    const ArrangementEdge& e = arr_.edges[h / 2];
    const OrientedSegment& s = segs_[e.segment];
    const bool forward = e.along == (h % 2 == 0);
    p = forward ? s.from : s.to;
    q = forward ? s.to : s.from;
  }
  int CompareDirections(int a, int b) const {
    SumPoint a0, a1, b0, b1;
    Direction(a, a0, a1);
    Direction(b, b0, b1);
    return ComparePolarAngle(a0, a1, b0, b1);
  }
  // Outgoing half-edges of v, counter-clockwise from angle 0.
  int Degree(int v) const { return first_[v + 1] - first_[v]; }
  int Out(int v, int k) const { return out_[first_[v] + k]; }
  int Slot(int h) const { return pos_[h] - first_[Origin(h)]; }
  // The half-edge after h on the face to the left of h: the one just
  // clockwise from h's twin around h's destination.
  int Next(int h) const {
    const int v = Dest(h);
    const int d = Degree(v);
    return Out(v, (Slot(h ^ 1) + d - 1) % d);
  }

 private:
  const Arrangement& arr_;
  const std::vector<OrientedSegment>& segs_;
  std::vector<int> first_, out_, pos_;
};

int FindRoot(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

void BoundaryCycles(const HalfEdges& he, std::vector<int>& cycle_of, std::vector<int>& cycle_start);

// Windings of the faces, per boundary cycle. Returns false on deadline.
bool FaceWindings(const HalfEdges& he, const Arrangement& arr,
                  const std::vector<OrientedSegment>& segs, const Deadline& deadline,
                  const std::vector<int>& cycle_of, const std::vector<int>& cycle_start,
                  std::vector<int>& winding, TrimStats* stats) {
  std::vector<int> parent(arr.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const ArrangementEdge& e : arr.edges)
    parent[FindRoot(parent, e.from)] = FindRoot(parent, e.to);
  // The leftmost vertex of each component: always an input endpoint.
  std::vector<int> leftmost(arr.vertices.size(), -1);
  for (const ArrangementEdge& e : arr.edges) {
    for (int v : {e.from, e.to}) {
      if (!arr.exact[v]) continue;  // the leftmost point is an input endpoint
      int& best = leftmost[FindRoot(parent, v)];
      if (best < 0 || LexLess(arr.exact_point[v], arr.exact_point[best])) best = v;
    }
  }
  winding.assign(cycle_start.size(), 0);
  std::vector<char> known(cycle_start.size(), 0);
  std::vector<int> queue;
  for (const int p : leftmost) {
    if (p < 0) continue;
    ++stats->components;
    if (deadline.Expired()) return false;
    CSPACE_ASSERT(arr.exact[p]);
    // Every edge at p points into the right half-plane; the face left of p is
    // the one counter-clockwise after the last edge with angle below pi.
    const int d = he.Degree(p);
    int seed = he.Out(p, d - 1);
    for (int k = 0; k < d; ++k) {
      SumPoint a, b;
      he.Direction(he.Out(p, k), a, b);
      if (DirectionHalf(a, b) == 0) seed = he.Out(p, k);
    }
    winding[cycle_of[seed]] = WindingLeftOf(arr.exact_point[p], segs);
    known[cycle_of[seed]] = 1;
    queue.assign(1, cycle_of[seed]);
    // Crossing half-edge g from its left face to its right face changes the
    // winding by -Weight(g).
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int c = queue[qi];
      const int first = cycle_start[c];
      int g = first;
      do {
        const int other = cycle_of[g ^ 1];
        if (!known[other]) {
          known[other] = 1;
          winding[other] = winding[c] - he.Weight(g);
          queue.push_back(other);
        } else {
          CSPACE_ASSERT(winding[other] == winding[c] - he.Weight(g));
        }
        g = he.Next(g);
      } while (g != first);
    }
  }
  return true;
}

// v's coordinates rounded to nearest: exact for input endpoints (their
// rounded sum); for a crossing, from the exact rational (GMP) rounded by MPFR,
// so equal exact points always round alike.
double RoundToNearest(const CGAL::Gmpq& q) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.mpq(), MPFR_RNDN);
  const double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

CGAL::Gmpq ExactQ(double hi, double lo) { return CGAL::Gmpq(hi) + CGAL::Gmpq(lo); }

Point2 NearestPoint(const Arrangement& arr, const std::vector<OrientedSegment>& segs, int v) {
  const VertexWitness w = arr.witness[v];
  if (w.first < 0) return arr.vertices[v];
  const OrientedSegment& s = segs[w.first];
  const OrientedSegment& o = segs[w.second];
  {
    // The crossing a + (n / d) e of s = a + t e with o = c + u f is
    // (a d + n e) / d per coordinate, rounded by NearestQuotient.
    const CGAL::Mpzf ax = ExactX(s.from), ay = ExactY(s.from);
    const CGAL::Mpzf ex = ExactX(s.to) - ax, ey = ExactY(s.to) - ay;
    const CGAL::Mpzf cx = ExactX(o.from), cy = ExactY(o.from);
    const CGAL::Mpzf fx = ExactX(o.to) - cx, fy = ExactY(o.to) - cy;
    const CGAL::Mpzf n = (cx - ax) * fy - (cy - ay) * fx, d = ex * fy - ey * fx;
    const double x = NearestQuotient(ax * d + n * ex, d);
    const double y = NearestQuotient(ay * d + n * ey, d);
    if (!std::isnan(x) && !std::isnan(y)) return {x, y};
  }
  const CGAL::Gmpq ax = ExactQ(s.from.x, s.from.xl), ay = ExactQ(s.from.y, s.from.yl);
  const CGAL::Gmpq ex = ExactQ(s.to.x, s.to.xl) - ax, ey = ExactQ(s.to.y, s.to.yl) - ay;
  const CGAL::Gmpq cx = ExactQ(o.from.x, o.from.xl), cy = ExactQ(o.from.y, o.from.yl);
  const CGAL::Gmpq fx = ExactQ(o.to.x, o.to.xl) - cx, fy = ExactQ(o.to.y, o.to.yl) - cy;
  const CGAL::Gmpq t = ((cx - ax) * fy - (cy - ay) * fx) / (ex * fy - ey * fx);
  return {RoundToNearest(ax + t * ex), RoundToNearest(ay + t * ey)};
}

// The ring of half-edges hs as points: a vertex between two half-edges of
// the same direction is not a corner.
Ring RingOfHalfEdges(const HalfEdges& he, const Arrangement& arr,
                     const std::vector<OrientedSegment>& segs, const std::vector<int>& hs) {
  Ring ring;
  const size_t n = hs.size();
  for (size_t i = 0; i < n; ++i) {
    const int in = hs[(i + n - 1) % n], out = hs[i];
    if (he.CompareDirections(in, out) != 0) ring.push_back(NearestPoint(arr, segs, he.Origin(out)));
  }
  return ring;
}

// Follows the region boundary: after boundary half-edge h, turn clockwise
// around its destination from h's twin to the first boundary half-edge. That
// walk keeps the region on its left but may pass a vertex twice, where a hole
// touches the outer boundary (or two holes touch): the walk is then split at
// each repeated vertex into closed walks that pass every vertex once, so the
// hole comes out as its own clockwise ring, as a polygon with holes needs,
// not as a pinch of the outer ring. Appends the rings to `rings`.
void TraceRings(const HalfEdges& he, const Arrangement& arr,
                const std::vector<OrientedSegment>& segs, const std::vector<char>& boundary,
                std::vector<char>& used, int start, std::vector<Ring>& rings) {
  std::vector<int> walk;               // half-edges of the open part of the walk
  std::unordered_map<int, int> where;  // origin vertex -> its position in walk
  int h = start;
  do {
    used[h] = 1;
    const int v = he.Origin(h);
    if (const auto it = where.find(v); it != where.end()) {
      // The walk is back at v: walk[it->second..] is a closed sub-walk.
      const std::vector<int> loop(walk.begin() + it->second, walk.end());
      for (const int g : loop) where.erase(he.Origin(g));
      walk.resize(walk.size() - loop.size());
      rings.push_back(RingOfHalfEdges(he, arr, segs, loop));
    }
    where[v] = static_cast<int>(walk.size());
    walk.push_back(h);
    const int dest = he.Dest(h);
    const int d = he.Degree(dest);
    int slot = he.Slot(h ^ 1);
    int next = -1;
    for (int step = 0; step < d; ++step) {
      slot = (slot + d - 1) % d;
      if (boundary[he.Out(dest, slot)]) {
        next = he.Out(dest, slot);
        break;
      }
    }
    CSPACE_ASSERT(next >= 0);
    h = next;
  } while (h != start);
  rings.push_back(RingOfHalfEdges(he, arr, segs, walk));
}

// Puts each hole into the smallest outer ring that contains it. Rings are
// cleaned of what rounding to doubles degenerated first: a sliver narrower
// than the rounding collapses and is dropped (a hole so dropped only grows
// the region, by less than an ulp in width).
PolygonSet AssembleRings(std::vector<Ring> rings) {
  std::vector<Ring> outers, holes;
  for (Ring& raw : rings) {
    Ring r = RemoveDegeneracies(raw);
    if (r.size() < 3) continue;
    (SignedArea(r) > 0 ? outers : holes).push_back(std::move(r));
  }
  std::vector<double> area(outers.size());
  for (size_t i = 0; i < outers.size(); ++i) area[i] = SignedArea(outers[i]);
  PolygonSet out(outers.size());
  for (size_t i = 0; i < outers.size(); ++i) out[i].outer = std::move(outers[i]);
  for (Ring& hole : holes) {
    int best = -1;
    for (size_t i = 0; i < out.size(); ++i) {
      if (best >= 0 && area[i] >= area[best]) continue;
      // A vertex of the hole off the outer ring decides containment.
      for (const Point2& v : hole) {
        const PointLocation loc = LocatePoint(v, out[i].outer);
        if (loc == PointLocation::kBoundary) continue;
        if (loc == PointLocation::kInside) best = static_cast<int>(i);
        break;
      }
    }
    if (best >= 0) out[best].holes.push_back(std::move(hole));
  }
  return out;
}

using CGAL::Mpzf;

int Sign(const Mpzf& v) { return CGAL::sign(v); }

// Winding number of `full` at x = p + eps d + eps^2 left(d), where p is the
// origin of half-edge h and d its direction: a point of the face left of h.
// Each sign is taken lexicographically in (1, eps, eps^2); p is an input
// point or the crossing c + (T/D) e of two input segments.
class NearPointWinding {
 public:
  NearPointWinding(const HalfEdges& he, const Arrangement& arr,
                   const std::vector<OrientedSegment>& segs, int h)
      : p_(arr.vertices[he.Origin(h)]), err_(arr.error[he.Origin(h)]) {
    he.Direction(h, q0_, q1_);
    const VertexWitness w = arr.witness[he.Origin(h)];
    exact_ = w.first < 0;
    if (exact_) {
      p_exact_ = arr.exact_point[he.Origin(h)];
      return;
    }
    const OrientedSegment& s1 = segs[w.first];
    const OrientedSegment& s2 = segs[w.second];
    c_ = s1.from;
    ex_ = ExactX(s1.to) - ExactX(s1.from);
    ey_ = ExactY(s1.to) - ExactY(s1.from);
    const Mpzf fx = ExactX(s2.to) - ExactX(s2.from), fy = ExactY(s2.to) - ExactY(s2.from);
    t_ = (ExactX(s2.from) - ExactX(c_)) * fy - (ExactY(s2.from) - ExactY(c_)) * fx;
    d_ = ex_ * fy - ey_ * fx;
    d_sign_ = Sign(d_);
  }

  int Winding(const FullConvolution& full) const {
    int w = 0;
    // The exact point is within err_ of p_ (an input point's tail included:
    // the arrangement's error of an exact vertex is its tail).
    full.ForEachNearRow(p_.y, err_, [&](const OrientedSegment& s) {
      const SumPoint& a = s.from;
      const SumPoint& b = s.to;
      // Cheap rejections on rounded values: the ray at height p.y runs to +x.
      const double slack =
          err_ + std::fabs(a.yl) + std::fabs(b.yl) + std::fabs(a.xl) + std::fabs(b.xl);
      if (std::min(a.y, b.y) > p_.y + slack || std::max(a.y, b.y) < p_.y - slack) return;
      if (std::max(a.x, b.x) < p_.x - slack) return;
      const int sa = SideY(a), sb = SideY(b);
      const bool up = sa > 0 && sb < 0, down = sa < 0 && sb > 0;
      if (!up && !down) return;
      const int o = Orient(a, b);
      if (up && o > 0) ++w;
      if (down && o < 0) --w;
    });
    return w;
  }

 private:
  // sign(y(x) - v.y); never 0 since d is not the zero vector.
  int SideY(const SumPoint& v) const {
    int s0;
    if (exact_) {
      s0 = CompareY(p_exact_, v);
    } else if (std::fabs(p_.y - v.y) > err_ + std::fabs(v.yl)) {
      s0 = p_.y > v.y ? 1 : -1;
    } else {
      s0 = Sign(d_ * (ExactY(c_) - ExactY(v)) + t_ * ey_) * d_sign_;
    }
    if (s0 != 0) return s0;
    const int dy = CompareY(q1_, q0_);
    return dy != 0 ? dy : CompareX(q1_, q0_);
  }

  // sign of cross(b - a, x - a).
  int Orient(const SumPoint& a, const SumPoint& b) const {
    int s0;
    if (exact_) {
      s0 = Orientation(a, b, p_exact_);
    } else {
      const double l = (b.x - a.x) * (p_.y - a.y), r = (b.y - a.y) * (p_.x - a.x);
      const double tails = std::fabs(a.xl) + std::fabs(a.yl) + std::fabs(b.xl) + std::fabs(b.yl);
      const double bound =
          detail::kTwoProductErrorBound * (std::fabs(l) + std::fabs(r)) +
          1.01 * ((std::fabs(b.x - a.x) + std::fabs(b.y - a.y) + 2 * tails) * (err_ + tails) +
                  tails * (std::fabs(p_.x - a.x) + std::fabs(p_.y - a.y))) +
          detail::kUnderflowGuard;
      const double v = l - r;
      if (v > bound) {
        s0 = 1;
      } else if (-v > bound) {
        s0 = -1;
      } else {
        const Mpzf bx = ExactX(b) - ExactX(a), by = ExactY(b) - ExactY(a);
        const Mpzf base = bx * (ExactY(c_) - ExactY(a)) - by * (ExactX(c_) - ExactX(a));
        s0 = Sign(d_ * base + t_ * (bx * ey_ - by * ex_)) * d_sign_;
      }
    }
    if (s0 != 0) return s0;
    const int s1 = CrossSign(a, b, q0_, q1_);
    return s1 != 0 ? s1 : DotSign(a, b, q0_, q1_);
  }

  Point2 p_;
  double err_;
  SumPoint q0_, q1_;
  bool exact_ = true;
  SumPoint p_exact_;
  SumPoint c_;
  Mpzf ex_, ey_, t_, d_;
  int d_sign_ = 1;
};

void BoundaryCycles(const HalfEdges& he, std::vector<int>& cycle_of,
                    std::vector<int>& cycle_start) {
  const int nh = static_cast<int>(he.size());
  cycle_of.assign(nh, -1);
  cycle_start.clear();
  for (int h = 0; h < nh; ++h) {
    if (cycle_of[h] >= 0) continue;
    const int c = static_cast<int>(cycle_start.size());
    for (int g = h; cycle_of[g] < 0; g = he.Next(g)) cycle_of[g] = c;
    cycle_start.push_back(h);
  }
}

// Rings of the region whose faces are marked inside.
PolygonSet RegionOfFaces(const HalfEdges& he, const Arrangement& arr,
                         const std::vector<OrientedSegment>& segs, const std::vector<int>& cycle_of,
                         const std::vector<char>& inside) {
  const int nh = static_cast<int>(he.size());
  std::vector<char> boundary(nh, 0);
  for (int h = 0; h < nh; ++h) boundary[h] = inside[cycle_of[h]] && !inside[cycle_of[h ^ 1]];
  std::vector<char> used(nh, 0);
  std::vector<Ring> rings;
  for (int h = 0; h < nh; ++h) {
    if (boundary[h] && !used[h]) TraceRings(he, arr, segs, boundary, used, h, rings);
  }
  return AssembleRings(std::move(rings));
}

Error TrimCancelled() {
  return Error{Status::kCancelled, "the deadline passed while trimming", {}};
}

}  // namespace

Result<PolygonSet> TrimReduced(const Arrangement& arr, const std::vector<OrientedSegment>& reduced,
                               const FullConvolution& full, const Deadline& deadline,
                               TrimStats* stats) {
  TrimStats local;
  if (stats == nullptr) stats = &local;
  const HalfEdges he(arr, reduced);
  std::vector<int> cycle_of, cycle_start;
  BoundaryCycles(he, cycle_of, cycle_start);
  stats->cycles = cycle_start.size();
  std::vector<char> inside(cycle_start.size(), 0);
  for (size_t h = 0; h < he.size(); ++h) {
    if (he.Along(static_cast<int>(h)) > 0) inside[cycle_of[h]] = 1;
  }
  for (size_t c = 0; c < cycle_start.size(); ++c) {
    if (inside[c]) continue;
    if (deadline.Expired()) return TrimCancelled();
    ++stats->exact_tests;
    inside[c] = NearPointWinding(he, arr, reduced, cycle_start[c]).Winding(full) >= 1;
  }
  return RegionOfFaces(he, arr, reduced, cycle_of, inside);
}

Result<PolygonSet> TrimByWinding(const Arrangement& arr,
                                 const std::vector<OrientedSegment>& segments, int min_winding,
                                 const Deadline& deadline, TrimStats* stats) {
  TrimStats local;
  if (stats == nullptr) stats = &local;
  const HalfEdges he(arr, segments);
  std::vector<int> cycle_of, cycle_start, winding;
  BoundaryCycles(he, cycle_of, cycle_start);
  stats->cycles = cycle_start.size();
  if (!FaceWindings(he, arr, segments, deadline, cycle_of, cycle_start, winding, stats)) {
    return TrimCancelled();
  }
  std::vector<char> inside(cycle_start.size());
  for (size_t c = 0; c < inside.size(); ++c) inside[c] = winding[c] >= min_winding;
  return RegionOfFaces(he, arr, segments, cycle_of, inside);
}

int WindingLeftOf(const SumPoint& p, const std::vector<OrientedSegment>& segments) {
  int w = 0;
  for (const OrientedSegment& s : segments) {
    const SumPoint& a = s.from;
    const SumPoint& b = s.to;
    const int ya = CompareY(a, p), yb = CompareY(b, p);
    const bool up = ya <= 0 && yb > 0;
    const bool down = ya > 0 && yb <= 0;
    if (!up && !down) continue;
    int o = Orientation(a, b, p);
    if (o == 0) o = CompareY(b, a);  // p on the line: p - eps is left iff the edge rises
    if (up && o > 0) ++w;
    if (down && o < 0) --w;
  }
  return w;
}

Result<PolygonSet> TrimSegments(const std::vector<OrientedSegment>& segments,
                                const FullConvolution* full, const MinkowskiOptions& options,
                                MinkowskiStats* stats) {
  if (segments.empty()) return PolygonSet{};
  const auto arr = BuildArrangement(segments, {options.deadline, options.max_candidate_pairs,
                                               options.max_crossings, options.memory});
  if (!arr.ok()) return arr.error();
  TrimStats trim_stats;
  auto set = full == nullptr
                 ? TrimByWinding(arr.value(), segments, 1, options.deadline, &trim_stats)
                 : TrimReduced(arr.value(), segments, *full, options.deadline, &trim_stats);
  if (!set.ok()) return set.error();
  stats->intersections += arr.value().crossings;
  stats->vertices += arr.value().vertices.size();
  stats->edges += arr.value().edges.size();
  stats->faces += trim_stats.cycles;
  stats->exact_face_tests += trim_stats.exact_tests;
  return std::move(set).value();
}

}  // namespace cspace::geometry::internal
