#include "cspace/geometry/offset_pieces_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"

namespace cspace::geometry {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// Of the magnitude: the pieces lie the exact radius plus kLift out; the
// certificate asks kSlack beyond the exact radius (48 ulps of the magnitude
// below the lift, far above the rounding of its distance tests); a
// certified ring is within kCertified (the lift and the joints' rounding).
constexpr double kLift = 0x1p-44, kSlack = 0x1p-46, kCertified = 0x1p-43;
// Of the magnitude: how far from a source's curve a Q vertex may lie and
// still match it (Q's vertices carry their own rounding margin, 2^-49).
constexpr double kMatch = 0x1p-30;

double Dot(Vector2 a, Vector2 b) { return a.x * b.x + a.y * b.y; }
double Cross(Vector2 a, Vector2 b) { return a.x * b.y - a.y * b.x; }
// Coordinates are within kMaxCoordinate (1e100): squares cannot overflow.
double Norm(Vector2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
Point2 Along(Point2 o, Vector2 d, double t) { return {o.x + t * d.x, o.y + t * d.y}; }
Point2 OnCircle(Point2 c, double r, double angle) {
  return {c.x + r * std::cos(angle), c.y + r * std::sin(angle)};
}
double AngleOf(Point2 x, Point2 c) { return std::atan2(x.y - c.y, x.x - c.x); }
// The counter-clockwise angle from `from` to `to`, in [0, 2 pi).
double CcwAngle(double from, double to) {
  const double d = std::fmod(to - from, kTwoPi);
  return d < 0 ? d + kTwoPi : d;
}
Box2 Grown(Box2 b, double by) { return {b.x0 - by, b.y0 - by, b.x1 + by, b.y1 + by}; }
Box2 BoxOf(Point2 a, Point2 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

// Where a piece of the boundary can come from: an edge of a core moved out
// by the radius (`line`), or the circle about a core vertex.
struct Source {
  bool line = false;
  Point2 p, q;        // line: the core edge p -> q, the core on its left; circle: centre p
  Vector2 n;          // line: the outward unit normal (to the right of p -> q)
  double exact = 0;   // the core's radius
  double radius = 0;  // the pieces': exact + the lift
  // Along a polygon core's ring: a line's next source is the circle at its
  // end, a circle's the line leaving its centre (tangent joints both).
  int next = -1;
};

// A core's edge (or point, p == q) that no piece may come nearer than its
// radius: the certificate's test.
struct Core {
  Point2 p, q;
  double exact = 0;
};

double SegmentDistance(Point2 x, Point2 p, Point2 q) {
  const Vector2 d = q - p;
  const double l2 = Dot(d, d);
  const double t = l2 > 0 ? std::clamp(Dot(x - p, d) / l2, 0.0, 1.0) : 0.0;
  return Norm(x - Along(p, d, t));
}

double SegmentsDistance(Point2 a, Point2 b, Point2 p, Point2 q) {
  // A proper crossing; touching and overlap leave an end at distance 0.
  if (Orientation(a, b, p) * Orientation(a, b, q) < 0 &&
      Orientation(p, q, a) * Orientation(p, q, b) < 0) {
    return 0;
  }
  return std::min({SegmentDistance(a, p, q), SegmentDistance(b, p, q), SegmentDistance(p, a, b),
                   SegmentDistance(q, a, b)});
}

// An arc with its ends and their directions, for the distance tests.
struct ArcFrame {
  Point2 c;
  double r, sweep;
  Vector2 u0, u1;  // the ends' directions from the centre
  Point2 a0, a1;   // the ends

  explicit ArcFrame(const CurvePiece& arc)
      : c(arc.center),
        r(arc.radius),
        sweep(arc.sweep),
        u0{std::cos(arc.start), std::sin(arc.start)},
        u1{std::cos(arc.start + arc.sweep), std::sin(arc.start + arc.sweep)},
        a0(Along(c, u0, r)),
        a1(Along(c, u1, r)) {}

  // Whether direction v (from the centre) lies within the arc's turn.
  bool Holds(Vector2 v) const {
    if (sweep <= std::numbers::pi) return Cross(u0, v) >= 0 && Cross(v, u1) >= 0;
    return !(Cross(u1, v) > 0 && Cross(v, u0) > 0);
  }
  double PointDistance(Point2 x) const {
    if (Holds(x - c)) return std::fabs(Norm(x - c) - r);
    return std::min(Norm(x - a0), Norm(x - a1));
  }
};

// The distance from a counter-clockwise arc to the segment pq: at an end of
// either, at a crossing, or where the arc's radius is normal to the segment
// (the only interior critical points of the distance).
double ArcSegmentDistance(const ArcFrame& arc, Point2 p, Point2 q) {
  double best = std::min({SegmentDistance(arc.a0, p, q), SegmentDistance(arc.a1, p, q),
                          arc.PointDistance(p), arc.PointDistance(q)});
  const Vector2 d = q - p;
  const double l2 = Dot(d, d);
  if (l2 == 0) return best;
  const double t = Dot(arc.c - p, d) / l2;
  const Point2 f = Along(p, d, t);  // the foot of the centre on pq's line
  const double h = Norm(f - arc.c);
  if (t >= 0 && t <= 1 && h > 0 && arc.Holds(f - arc.c))
    best = std::min(best, std::fabs(h - arc.r));
  if (h < arc.r) {
    const double s = std::sqrt(arc.r * arc.r - h * h) / std::sqrt(l2);
    for (double u : {t - s, t + s}) {
      if (u >= 0 && u <= 1 && arc.Holds(Along(p, d, u) - arc.c)) return 0;
    }
  }
  return best;
}

Box2 ArcBox(const CurvePiece& arc) {
  Box2 b = BoxOf(PieceStart(arc), PieceEnd(arc));
  for (int k = 0; k < 4; ++k) {
    const double axis = k * std::numbers::pi / 2;
    if (CcwAngle(arc.start, axis) > arc.sweep) continue;
    const Point2 e = OnCircle(arc.center, arc.radius, axis);
    b = {std::min(b.x0, e.x), std::min(b.y0, e.y), std::max(b.x1, e.x), std::max(b.y1, e.y)};
  }
  return b;
}

// Items by their boxes in the cells of a bucket grid (CellBuckets); a
// query lists each item once (a stamp per item).
class BoxIndex {
 public:
  explicit BoxIndex(std::vector<Box2> boxes) : boxes_(std::move(boxes)), stamp_(boxes_.size(), 0) {
    Box2 all = boxes_.empty() ? Box2{} : boxes_[0];
    for (const Box2& b : boxes_) all = Union(all, b);
    const int side = std::clamp(static_cast<int>(std::sqrt(double(boxes_.size()))), 1, 1024);
    grid_ = BucketGrid::Over(all, side, side);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;
    for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
      grid_.ForCellsOfBox(boxes_[i], [&](int c, int r) {
        entries.push_back({static_cast<std::uint32_t>(grid_.Cell(c, r)), i});
      });
    }
    cells_ = CellBuckets(grid_.Cells(), entries);
  }
  // Calls f(i) for every item whose box meets `box`; stops when f is false.
  template <class F>
  bool ForBox(const Box2& box, F&& f) {
    ++now_;
    bool go = true;
    grid_.ForCellsOfBox(box, [&](int c, int r) {
      for (const std::uint32_t i : cells_.Items(grid_.Cell(c, r))) {
        if (!go) return;
        if (stamp_[i] == now_) continue;
        stamp_[i] = now_;
        const Box2& b = boxes_[i];
        if (b.x0 > box.x1 || b.x1 < box.x0 || b.y0 > box.y1 || b.y1 < box.y0) continue;
        go = f(i);
      }
    });
    return go;
  }

 private:
  std::vector<Box2> boxes_;
  std::vector<unsigned> stamp_;
  unsigned now_ = 0;
  BucketGrid grid_;
  CellBuckets cells_;
};

// The sources and cores of one shape: every edge of a polygon core and its
// convex vertices' circles; a point's circle; a segment's two sides and ends.
void AddShape(const RoundedShape2& s, double lift, std::vector<Source>& sources,
              std::vector<Core>& cores) {
  auto line = [&](Point2 p, Point2 q) {
    const Vector2 d = q - p;
    const double len = Norm(d);
    const Vector2 n =
        len > 0 ? Vector2{d.y / len, -d.x / len} : Vector2{};  // len 0 matches nothing
    sources.push_back({true, p, q, n, s.radius, s.radius + lift, -1});
  };
  auto circle = [&](Point2 c) {
    sources.push_back({false, c, c, {}, s.radius, s.radius + lift, -1});
  };
  if (s.core == RoundedShape2::Core::kPolygon) {
    std::vector<const Ring*> rings = {&s.polygon.outer};
    for (const Ring& h : s.polygon.holes) rings.push_back(&h);
    for (const Ring* r : rings) {
      const std::size_t n = r->size(), first = sources.size();
      // Edge i is line source first + 2 i, the circle at its end (when
      // convex) first + 2 i + 1.
      for (std::size_t i = 0; i < n; ++i) {
        const Point2& p = (*r)[i];
        const Point2& q = (*r)[(i + 1) % n];
        line(p, q);
        circle(q);
        cores.push_back({p, q, s.radius});
      }
      for (std::size_t i = 0; i < n; ++i) {
        sources[first + 2 * i].next = static_cast<int>(first + 2 * i + 1);
        sources[first + 2 * i + 1].next = static_cast<int>(first + 2 * ((i + 1) % n));
      }
      // Reflex and flat vertices' circles never bound the offset: emptied
      // (a radius no piece matches).
      for (std::size_t i = 0; i < n; ++i) {
        if (Orientation((*r)[i], (*r)[(i + 1) % n], (*r)[(i + 2) % n]) <= 0) {
          sources[first + 2 * i + 1].exact = -1;
        }
      }
    }
    return;
  }
  const Point2 b = s.core == RoundedShape2::Core::kSegment ? s.b : s.a;
  cores.push_back({s.a, b, s.radius});
  circle(s.a);
  if (b == s.a) return;
  circle(b);
  line(s.a, b);
  line(b, s.a);
}

// Where the Q polygon's edges of one source run, as a Q edge matches it:
// both ends at the source's distance within `tol` (lines: on its outer
// side, in its direction; circles: the edge's line at that distance, the
// centre on its left).
struct Matcher {
  const std::vector<Source>& sources;
  BoxIndex& index;
  double tol;

  int Match(Point2 u, Point2 v) const {
    const Point2 m{(u.x + v.x) / 2, (u.y + v.y) / 2};
    const Vector2 e = v - u;
    const double len = Norm(e);
    if (len == 0) return -1;
    int best_line = -1, best_circle = -1;
    double line_gap = 0, circle_gap = 0;
    index.ForBox({m.x, m.y, m.x, m.y}, [&](std::size_t i) {
      const Source& s = sources[i];
      if (s.line) {
        const Vector2 d = s.q - s.p;
        if (Dot(e, d) <= 0) return true;
        const double du = Dot(u - s.p, s.n) - s.exact, dv = Dot(v - s.p, s.n) - s.exact;
        if (std::fabs(du) > tol || std::fabs(dv) > tol) return true;
        // Among collinear edges, the one whose extent is nearest the midpoint.
        const double t = Dot(m - s.p, d) / Dot(d, d);
        const double gap = t < 0 ? -t : t > 1 ? t - 1 : 0;
        if (best_line < 0 || gap < line_gap) best_line = static_cast<int>(i), line_gap = gap;
        return true;
      }
      const double side = Cross(e, s.p - u) / len;  // > 0: the centre on the left
      if (side <= 0 || std::fabs(side - s.exact) > tol) return true;
      const double gap = Norm(m - s.p);
      if (best_circle < 0 || gap < circle_gap) best_circle = static_cast<int>(i), circle_gap = gap;
      return true;
    });
    return best_line >= 0 ? best_line : best_circle;
  }
};

Point2 Nearest(Point2 w, Point2 a, Point2 b) { return Norm(a - w) <= Norm(b - w) ? a : b; }

// The crossing of two sources' curves nearest w (the Q polygon's joint).
std::optional<Point2> Joint(const Source& a, const Source& b, Point2 w, double tol) {
  if (a.line && b.line) {
    const double ca = Dot(a.p - Point2{}, a.n) + a.radius;
    const double cb = Dot(b.p - Point2{}, b.n) + b.radius;
    const double det = Cross(a.n, b.n);
    if (std::fabs(det) < 0x1p-26) {
      // Parallel: one line (collinear edges of two cores), else no joint.
      const double wa = Dot(w - Point2{}, a.n) - ca, wb = Dot(w - Point2{}, b.n) - cb;
      if (std::fabs(wa) > tol || std::fabs(wb) > tol) return std::nullopt;
      return Point2{w.x - wa * a.n.x, w.y - wa * a.n.y};
    }
    return Point2{(ca * b.n.y - cb * a.n.y) / det, (a.n.x * cb - b.n.x * ca) / det};
  }
  if (!a.line && !b.line) {
    const Vector2 d = b.p - a.p;
    const double dist = Norm(d);
    if (dist == 0) return std::nullopt;
    const double along = (dist * dist + a.radius * a.radius - b.radius * b.radius) / (2 * dist);
    const double h2 = a.radius * a.radius - along * along;
    if (h2 < -0x1p-40 * a.radius * a.radius) return std::nullopt;
    const double h = std::sqrt(std::max(h2, 0.0));
    const Vector2 e{d.x / dist, d.y / dist};
    const Point2 base = Along(a.p, e, along);
    return Nearest(w, Along(base, {-e.y, e.x}, h), Along(base, {e.y, -e.x}, h));
  }
  const Source& l = a.line ? a : b;
  const Source& c = a.line ? b : a;
  // The tangent joint of an edge's offset and its end vertex's arc.
  if (l.radius == c.radius && (a.line ? c.p == l.q : c.p == l.p)) {
    return Along(c.p, l.n, c.radius);
  }
  const Point2 o = Along(l.p, l.n, l.radius);
  const Vector2 dir = l.q - l.p;
  const double len = Norm(dir);
  const Vector2 u{dir.x / len, dir.y / len};
  const double t0 = Dot(c.p - o, u);
  const double h = Cross(u, c.p - o);
  const double disc = c.radius * c.radius - h * h;
  if (disc < -0x1p-40 * c.radius * c.radius) return std::nullopt;
  const double s = std::sqrt(std::max(disc, 0.0));
  return Nearest(w, Along(o, u, t0 - s), Along(o, u, t0 + s));
}

struct RingBuilder {
  const std::vector<Source>& sources;
  BoxIndex& cores_index;
  const std::vector<Core>& cores;
  double tol;           // matching, and pieces too short to keep
  double slack;         // the certificate's margin over the exact radius
  double reach;         // how far a joint may lie from the Q polygon's
  double around_bound;  // Q's

  // Every piece at least its radius plus the slack from every core.
  bool Certified(const CurvePiece& piece) const {
    if (piece.kind == CurvePiece::Kind::kLine) {
      return cores_index.ForBox(BoxOf(piece.a, piece.b), [&](std::size_t i) {
        const Core& k = cores[i];
        return SegmentsDistance(piece.a, piece.b, k.p, k.q) >= k.exact + slack;
      });
    }
    const ArcFrame arc(piece);
    return cores_index.ForBox(ArcBox(piece), [&](std::size_t i) {
      const Core& k = cores[i];
      // The arc is at least |centre to pq| - radius from pq.
      if (SegmentDistance(arc.c, k.p, k.q) - arc.r >= k.exact + 2 * slack) return true;
      return ArcSegmentDistance(arc, k.p, k.q) >= k.exact + slack;
    });
  }

  // Q's edges [begin, end) (cyclic) of one source; a line that Q leaves out
  // (between two tangent polylines that meet on it) has begin == end.
  struct Run {
    int source;
    std::size_t begin, end;
  };

  // The runs of Q's ring, starting where the source changes, with the
  // offset edges between two convex corners' arcs put back; one run when
  // one source goes all round.
  std::optional<std::vector<Run>> Runs(const Ring& ring, const Matcher& matcher) const {
    const std::size_t n = ring.size();
    std::vector<int> src(n);
    for (std::size_t k = 0; k < n; ++k) {
      src[k] = matcher.Match(ring[k], ring[(k + 1) % n]);
      if (src[k] < 0) return std::nullopt;
    }
    std::size_t first = n;
    for (std::size_t k = 0; k < n && first == n; ++k) {
      if (src[k] != src[(k + n - 1) % n]) first = k;
    }
    if (first == n) return std::vector<Run>{{src[0], 0, 0}};  // one source all round
    std::vector<Run> runs;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (first + k) % n;
      if (src[i] != src[(i + n - 1) % n]) {
        if (!runs.empty()) runs.back().end = i;
        runs.push_back({src[i], i, i});
      }
    }
    runs.back().end = first;
    std::vector<Run> out;
    for (std::size_t j = 0; j < runs.size(); ++j) {
      out.push_back(runs[j]);
      // Q leaves out an offset edge between two arcs whose polylines meet
      // on it, and an arc of one piece between two offset edges (the piece's
      // ends on both lines).
      const int between = sources[runs[j].source].next;
      const int next = runs[(j + 1) % runs.size()].source;
      if (between >= 0 && sources[between].next == next && sources[between].exact > 0) {
        out.push_back({between, runs[j].end, runs[j].end});
      }
    }
    return out;
  }

  // The piece of run j from joint a to joint b; nullopt when it is down to
  // rounding (left out); *bad when it runs backwards.
  std::optional<CurvePiece> Piece(const Run& run, const Ring& ring, Point2 a, Point2 b, bool* bad,
                                  double* past) const {
    const Source& s = sources[run.source];
    if (s.line) {
      const double len = Norm(s.q - s.p);
      const double from = Dot(a - s.p, s.q - s.p) / len, to = Dot(b - s.p, s.q - s.p) / len;
      *bad = to - from < -tol;
      if (to - from <= tol) return std::nullopt;
      // Past its edge's ends the line is farther than the radius from the
      // core (the exact boundary turns away there, onto arcs that Q's
      // polylines cover): a point e past an end is within e of that end's
      // offset, a point of the exact union.
      *past = std::max({0.0, -from, to - len});
      return LinePiece(a, b);
    }
    // The run's own turn about the centre, edge by edge.
    const std::size_t n = ring.size();
    double span = 0;
    for (std::size_t k = run.begin; k != run.end; k = (k + 1) % n) {
      span += CcwAngle(AngleOf(ring[k], s.p), AngleOf(ring[(k + 1) % n], s.p));
    }
    const double a0 = AngleOf(a, s.p);
    double sweep = CcwAngle(a0, AngleOf(b, s.p));
    // Q's polyline (its vertices on tangents, around_bound out) falls short
    // of the arc's ends by up to a piece's angle at each; a sweep half a
    // turn beyond Q's is b come out before a, and one more than two pieces
    // beyond it the long way round (a hidden arc whose joints crossed).
    const double piece = 2 * std::acos(std::min(1.0, s.exact / (s.exact + around_bound)));
    if (sweep > span + std::numbers::pi) sweep -= kTwoPi;
    *bad = sweep * s.radius < -tol || sweep > span + 2 * piece + 0.05;
    if (sweep * s.radius <= tol) return std::nullopt;
    return ArcPiece(s.p, s.radius, a0, sweep);
  }

  // The ring's pieces; *past: how far the farthest line runs past its
  // edge's ends (the ring is within that of the exact union).
  std::optional<CurvedRing> Build(const Ring& ring, const Matcher& matcher, double* past) const {
    auto found = Runs(ring, matcher);
    if (!found) return std::nullopt;
    std::vector<Run>& runs = *found;
    if (runs.size() == 1) {  // a disk
      const Source& s = sources[runs[0].source];
      if (s.line) return std::nullopt;
      CurvedRing out = {ArcPiece(s.p, s.radius, 0, kTwoPi)};
      if (!Certified(out[0])) return std::nullopt;
      return out;
    }
    // joint[j]: where run j starts, the crossing of its curve and the one
    // before nearest Q's vertex there.
    std::vector<Point2> joint(runs.size());
    auto join = [&](std::size_t j) {
      const Source& before = sources[runs[(j + runs.size() - 1) % runs.size()].source];
      const Point2& w = ring[runs[j].begin];
      auto x = Joint(before, sources[runs[j].source], w, tol);
      if (!x || !std::isfinite(x->x) || !std::isfinite(x->y) || Norm(*x - w) > reach) {
        return false;
      }
      joint[j] = *x;
      return true;
    };
    for (std::size_t j = 0; j < runs.size(); ++j) {
      if (!join(j)) return std::nullopt;
    }
    // A run whose piece runs backwards between its joints is hidden in the
    // exact union: a feature of Q's polylines (an edge's offset poking out
    // between two corners' tangent polylines that are coarser than their
    // arcs, which cross before it). It is dropped and its neighbours joined
    // directly; whatever is left is certified below as always.
    for (std::size_t j = 0; j < runs.size() && runs.size() > 2;) {
      bool backwards = false;
      double beyond = 0;
      Piece(runs[j], ring, joint[j], joint[(j + 1) % runs.size()], &backwards, &beyond);
      if (!backwards) {
        ++j;
        continue;
      }
      runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(j));
      joint.erase(joint.begin() + static_cast<std::ptrdiff_t>(j));
      j %= runs.size();  // the run after, which now starts at a new joint
      if (!join(j)) return std::nullopt;
      if (j > 0) --j;  // and the run before, which now ends there
    }
    CurvedRing out;
    for (std::size_t j = 0; j < runs.size(); ++j) {
      bool bad = false;
      double beyond = 0;
      auto piece = Piece(runs[j], ring, joint[j], joint[(j + 1) % runs.size()], &bad, &beyond);
      if (bad) return std::nullopt;
      *past = std::max(*past, beyond);
      if (!piece) continue;
      if (!Certified(*piece)) return std::nullopt;
      out.push_back(std::move(*piece));
    }
    if (out.empty()) return std::nullopt;
    return out;
  }
};

// A convex core's offset is its whole curve, in order (no piece is
// trimmed): each edge moved out, then the arc over its end vertex's normal
// cone. O(n).
CurvedRing ConvexOffsetRing(const Ring& core, double radius) {
  CurvedRing out;
  const std::size_t n = core.size();
  auto normal = [&](std::size_t i) {
    const Vector2 d = core[(i + 1) % n] - core[i];
    const double len = Norm(d);
    return Vector2{d.y / len, -d.x / len};
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = core[i];
    const Point2& q = core[(i + 1) % n];
    const Vector2 u = normal(i), v = normal((i + 1) % n);
    out.push_back(LinePiece(Along(p, u, radius), Along(q, u, radius)));
    const double a0 = std::atan2(u.y, u.x);
    out.push_back(ArcPiece(q, radius, a0, CcwAngle(a0, std::atan2(v.y, v.x))));
  }
  return out;
}

}  // namespace

OffsetPieces OffsetBoundaryPieces(const std::vector<RoundedShape2>& offsets,
                                  const PolygonSet& around, double around_bound, double magnitude,
                                  double max_bound) {
  const double lift = kLift * magnitude, certified = kCertified * magnitude;
  OffsetPieces out;
  out.bound = certified;
  if (offsets.size() == 1 && around.size() == 1 &&
      offsets[0].core == RoundedShape2::Core::kPolygon && offsets[0].polygon.holes.empty() &&
      IsConvex(offsets[0].polygon.outer)) {
    CurvedPolygon2 c;
    c.outer = ConvexOffsetRing(offsets[0].polygon.outer, offsets[0].radius + lift);
    out.arcs = out.lines = offsets[0].polygon.outer.size();
    out.polygons.push_back(std::move(c));
    return out;
  }
  std::vector<Source> sources;
  std::vector<Core> cores;
  for (const RoundedShape2& s : offsets) AddShape(s, lift, sources, cores);
  const double pad = 2 * around_bound + lift;
  // Sources by where their pieces lie (the offset edge, the circle), cores
  // by where they reach (their radius about them).
  std::vector<Box2> source_boxes, core_boxes;
  for (const Source& s : sources) {
    source_boxes.push_back(s.line
                               ? Grown(BoxOf(Along(s.p, s.n, s.radius), Along(s.q, s.n, s.radius)),
                                       pad + 2 * std::sqrt(2 * around_bound * s.radius))
                               : Grown(BoxOf(s.p, s.p), s.radius + pad));
  }
  for (const Core& k : cores) core_boxes.push_back(Grown(BoxOf(k.p, k.q), k.exact + lift));
  BoxIndex source_index(std::move(source_boxes)), core_index(std::move(core_boxes));
  const double tol = kMatch * magnitude;
  double smallest = std::numeric_limits<double>::infinity();
  for (const Source& s : sources) {
    if (s.exact > 0) smallest = std::min(smallest, s.exact);
  }
  const Matcher matcher{sources, source_index, tol};
  const RingBuilder builder{sources, core_index, cores, tol, kSlack * magnitude,
                            // A joint within half the smallest radius of Q's: the band between
                            // Q's ring and ours is then too thin to hold a whole offset (each
                            // holds a disk of its radius), so a ring outside the exact union that
                            // follows Q's contains what Q's does of it.
                            smallest / 2, around_bound};

  auto ring_of = [&](const Ring& ring) {
    double past = 0;
    auto curved = sources.empty() ? std::nullopt : builder.Build(ring, matcher, &past);
    if (curved && past > tol) {
      if (past + certified > std::max(max_bound, around_bound)) {
        curved.reset();  // the polygon's ring is nearer
      } else {
        ++out.wide_rings;
        out.bound = std::max(out.bound, past + certified);
      }
    }
    if (!curved) {
      ++out.line_rings;
      out.bound = std::max(out.bound, around_bound);
      out.lines += ring.size();
      return LineRing(ring);
    }
    for (const CurvePiece& p : *curved) ++(p.kind == CurvePiece::Kind::kArc ? out.arcs : out.lines);
    return std::move(*curved);
  };
  for (const PolygonWithHoles& p : around) {
    CurvedPolygon2 c;
    c.outer = ring_of(p.outer);
    for (const Ring& h : p.holes) c.holes.push_back(ring_of(h));
    out.polygons.push_back(std::move(c));
  }
  return out;
}

Result<OffsetPieces> OffsetUnionPieces(const std::vector<RoundedShape2>& offsets, double tolerance,
                                       double coarse, double magnitude,
                                       const MinkowskiOptions& options) {
  // Within the tolerance first (a polygon coarser than it may leave a ring
  // beyond it), then fewer rings as edges.
  auto rank = [&](const OffsetPieces& a) { return std::pair{a.bound > tolerance, a.line_rings}; };
  std::optional<OffsetPieces> best;
  for (double t = coarse; t >= tolerance / 256; t /= 16) {
    PolygonSet sums;
    double bound = 0;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      auto p = ConservativePolygon(offsets[i], t, magnitude, options, static_cast<int>(i));
      if (!p.ok()) return p.error();
      bound = std::max(bound, p.value().bound);
      sums.push_back(std::move(p.value().polygon));
    }
    if (sums.size() > 1) {
      auto united = UnionPolygons(sums, options);
      if (!united.ok()) return united.error();
      sums = std::move(united).value();
    }
    OffsetPieces pieces = OffsetBoundaryPieces(offsets, sums, bound, magnitude, tolerance);
    if (!best || rank(pieces) < rank(*best)) best = std::move(pieces);
    if (rank(*best) == std::pair{false, std::size_t{0}}) break;
  }
  return std::move(*best);
}

double CurvedRingArea(const CurvedRing& ring) {
  auto ends = [](const CurvePiece& p) { return std::pair{PieceStart(p), PieceEnd(p)}; };
  double twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const CurvePiece& p = ring[i];
    const auto [a, b] = ends(p);
    const Point2 next = ends(ring[(i + 1) % ring.size()]).first;  // closes a rounding gap
    twice += a.x * b.y - b.x * a.y + b.x * next.y - next.x * b.y;
    if (p.kind == CurvePiece::Kind::kArc) {
      twice += p.radius * p.radius * (p.sweep - std::sin(p.sweep));
    }
  }
  return twice / 2;
}

}  // namespace cspace::geometry
