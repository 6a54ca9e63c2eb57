#include "cspace/geometry/curved_polygon_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

#include "cspace/geometry/convex_hull_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"

namespace cspace::geometry {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

Error PieceError(Status status, std::string message, int input_id, int ring, int piece) {
  return Error{status, std::move(message), {Location{input_id, ring, piece}}};
}

bool Finite(Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
double MaxAbs(Point2 p) { return std::max(std::fabs(p.x), std::fabs(p.y)); }

// An arc's rational quadratic segments: one per pi/2 of its sweep (or part).
std::size_t ArcSegmentCount(double sweep) {
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(std::fabs(sweep) / (std::numbers::pi / 2) - 1e-12)));
}

std::optional<Error> ValidatePiece(const CurvePiece& p, int input_id, int ring, int index) {
  auto fail = [&](Status s, const std::string& m) {
    return PieceError(s, "piece " + std::to_string(index) + ": " + m, input_id, ring, index);
  };
  switch (p.kind) {
    case CurvePiece::Kind::kLine:
      if (!Finite(p.a) || !Finite(p.b)) return fail(Status::kNonFiniteCoordinate, "not finite");
      if (MaxAbs(p.a) > kMaxCoordinate || MaxAbs(p.b) > kMaxCoordinate) {
        return fail(Status::kCoordinateTooLarge, "a coordinate exceeds 1e100");
      }
      if (p.a == p.b) return fail(Status::kTooFewVertices, "a line needs two distinct points");
      return std::nullopt;
    case CurvePiece::Kind::kArc:
      if (!Finite(p.center) || !std::isfinite(p.radius) || !std::isfinite(p.start) ||
          !std::isfinite(p.sweep)) {
        return fail(Status::kNonFiniteCoordinate, "not finite");
      }
      if (MaxAbs(p.center) + p.radius > kMaxCoordinate) {
        return fail(Status::kCoordinateTooLarge, "the arc reaches beyond 1e100");
      }
      if (!(p.radius > 0)) return fail(Status::kZeroArea, "an arc needs a radius above 0");
      if (!(std::fabs(p.sweep) > 0) || std::fabs(p.sweep) > kTwoPi * (1 + 1e-15)) {
        return fail(Status::kMalformedText, "an arc turns by more than 0 and at most 2 pi");
      }
      return std::nullopt;
    case CurvePiece::Kind::kBSpline: {
      const Result<BSpline2> v = ValidateBSpline(p.spline, input_id);
      if (v.ok()) return std::nullopt;
      const int point = v.error().locations.empty() ? -1 : v.error().locations[0].vertex;
      return fail(
          v.error().status,
          (point >= 0 ? "control point " + std::to_string(point) + ": " : "") + v.error().message);
    }
  }
  return std::nullopt;
}

std::optional<Error> ValidateRing(const CurvedRing& r, int input_id, int ring) {
  if (r.empty())
    return PieceError(Status::kTooFewVertices, "a ring needs a piece", input_id, ring, -1);
  double magnitude = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (auto e = ValidatePiece(r[i], input_id, ring, static_cast<int>(i))) return e;
    magnitude = std::max({magnitude, MaxAbs(PieceStart(r[i])), MaxAbs(PieceEnd(r[i]))});
  }
  const double join = 1e-9 * (1 + magnitude);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const std::size_t next = (i + 1) % r.size();
    const Point2 e = PieceEnd(r[i]), s = PieceStart(r[next]);
    const double gap = std::hypot(e.x - s.x, e.y - s.y);
    if (gap > join) {
      return PieceError(Status::kMalformedText,
                        "piece " + std::to_string(next) + " starts at (" + Num(s.x) + ", " +
                            Num(s.y) + ") but piece " + std::to_string(i) + " ends at (" +
                            Num(e.x) + ", " + Num(e.y) + "): the pieces of a ring must join",
                        input_id, ring, static_cast<int>(next));
    }
  }
  return std::nullopt;
}

}  // namespace

Point2 PieceStart(const CurvePiece& p) {
  switch (p.kind) {
    case CurvePiece::Kind::kLine:
      return p.a;
    case CurvePiece::Kind::kArc:
      return {p.center.x + p.radius * std::cos(p.start), p.center.y + p.radius * std::sin(p.start)};
    case CurvePiece::Kind::kBSpline:
      return p.spline.points.front();
  }
  return {};
}

Point2 PieceEnd(const CurvePiece& p) {
  switch (p.kind) {
    case CurvePiece::Kind::kLine:
      return p.b;
    case CurvePiece::Kind::kArc: {
      const double e = p.start + p.sweep;
      return {p.center.x + p.radius * std::cos(e), p.center.y + p.radius * std::sin(e)};
    }
    case CurvePiece::Kind::kBSpline:
      return p.spline.points.back();
  }
  return {};
}

CurvedRing LineRing(const Ring& ring) {
  CurvedRing out;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    out.push_back(LinePiece(ring[k], ring[(k + 1) % ring.size()]));
  }
  return out;
}

Result<CurvedPolygon2> ValidateCurvedPolygon(const CurvedPolygon2& polygon, int input_id) {
  if (auto e = ValidateRing(polygon.outer, input_id, Location::kOuterRing)) return *e;
  for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
    if (auto e = ValidateRing(polygon.holes[h], input_id, static_cast<int>(h))) return *e;
  }
  return polygon;
}

std::vector<Bezier2> PieceSegments(const CurvePiece& p) {
  switch (p.kind) {
    case CurvePiece::Kind::kLine: {
      Bezier2 b;
      b.points = {p.a, p.b};
      return {b};
    }
    case CurvePiece::Kind::kArc: {
      const auto parts = static_cast<double>(ArcSegmentCount(p.sweep));
      std::vector<Bezier2> out;
      for (double k = 0; k < parts; ++k) {
        out.push_back(CircularArc(p.center, p.radius, p.start + p.sweep * k / parts,
                                  p.start + p.sweep * (k + 1) / parts));
      }
      return out;
    }
    case CurvePiece::Kind::kBSpline:
      return BezierSegments(p.spline);
  }
  return {};
}

namespace {

double DistToSegment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

// The index of p among the hull's vertices, inserting it where it lies on an
// edge; -1 when it is strictly inside (exact orientations).
int HullIndex(Ring* hull, Point2 p) {
  const std::size_t n = hull->size();
  for (std::size_t i = 0; i < n; ++i) {
    if ((*hull)[i] == p) return static_cast<int>(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = (*hull)[i], b = (*hull)[(i + 1) % n];
    if (Orientation(a, b, p) == 0 && OnSegment(p, a, b)) {
      hull->insert(hull->begin() + static_cast<std::ptrdiff_t>(i + 1), p);
      return static_cast<int>(i + 1);
    }
  }
  return -1;
}

// The counter-clockwise walk of the control points' hull from the first
// control point to the last, without the last; empty when it is not defined
// (an end inside the hull, or collinear points leaving the chord).
std::vector<Point2> HullWalk(const Bezier2& s) {
  const Point2 p0 = s.points.front(), pd = s.points.back();
  Ring hull = ConvexHull2(s.points);
  if (hull.size() < 3) {
    for (const Point2& p : s.points) {
      if (!OnSegment(p, p0, pd)) return {};
    }
    return {p0};
  }
  const int i0 = HullIndex(&hull, p0);
  if (i0 < 0) return {};
  const int i1 = HullIndex(&hull, pd);
  if (i1 < 0) return {};
  const int j0 = HullIndex(&hull, p0);  // an insertion of pd may have moved p0
  std::vector<Point2> walk;
  for (std::size_t i = static_cast<std::size_t>(j0); hull[i] != pd; i = (i + 1) % hull.size()) {
    walk.push_back(hull[i]);
  }
  return walk;
}

struct Walk {
  std::vector<Point2> points;
  std::vector<int> pieces;
  double bound = 0;
};

// Appends a segment's walk, halving it until the walk's bound (twice the
// largest control point distance from the chord) is within the tolerance.
std::optional<Error> AddSegment(const Bezier2& seg, int piece, double tolerance,
                                std::size_t max_vertices, int input_id, Walk* out) {
  struct Part {
    double u0, u1;
    int depth;
  };
  std::vector<Part> stack = {{0, 1, 0}};
  while (!stack.empty()) {
    const Part part = stack.back();
    stack.pop_back();
    const Bezier2 sub = part.u0 == 0 && part.u1 == 1 ? seg : SubCurve(seg, part.u0, part.u1);
    // w: the largest control point distance from the chord. With every
    // control point on one side of it the curve and the chord bound the part
    // of the hull the walk does not touch, so a walk point is within w of the
    // curve (its way to the chord crosses the curve); otherwise it is within
    // w of a chord point, which is within w of the curve (the curve crosses
    // the chord's normal there).
    double w = 0;
    int left = 0, right = 0;
    for (const Point2& p : sub.points) {
      w = std::max(w, DistToSegment(p, sub.points.front(), sub.points.back()));
      const int o = Orientation(sub.points.front(), sub.points.back(), p);
      left += o > 0, right += o < 0;
    }
    const double bound = left == 0 || right == 0 ? w : 2 * w;
    if (bound <= tolerance) {
      std::vector<Point2> walk = HullWalk(sub);
      if (!walk.empty()) {
        if (out->points.size() + walk.size() > max_vertices) {
          return Error{Status::kLimitExceeded,
                       "the curved shape's polygon has more than " + std::to_string(max_vertices) +
                           " vertices at this tolerance",
                       {Location{input_id, Location::kWholeInput, -1}},
                       Limit::kConvolutionSegments};
        }
        out->points.insert(out->points.end(), walk.begin(), walk.end());
        out->pieces.insert(out->pieces.end(), walk.size(), piece);
        out->bound = std::max(out->bound, bound);
        continue;
      }
    }
    if (part.depth >= 40) {
      return Error{Status::kPrecisionExceeded,
                   "piece " + std::to_string(piece) +
                       " does not settle into a polygon by 2^-40 of its parameter",
                   {Location{input_id, Location::kWholeInput, -1}}};
    }
    const double mid = (part.u0 + part.u1) / 2;
    stack.push_back({mid, part.u1, part.depth + 1});
    stack.push_back({part.u0, mid, part.depth + 1});
  }
  return std::nullopt;
}

// Drops a vertex within tolerance x 2^-30 (or 64 ulps of its coordinates,
// whichever is more) of the line through its neighbours and on the region's
// side of it (exact orientation), never two
// in a row: the walk touches a curve at a segment's end between two hull
// vertices on its tangent, so about half the vertices go. Each new edge
// passes outside the one vertex it skips, within that height of the old
// walk, which the bound takes in.
void DropFlatVertices(double tolerance, Walk* walk) {
  const std::size_t n = walk->points.size();
  std::vector<Point2> points;
  std::vector<int> pieces;
  double added = 0;
  bool dropped = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& v = walk->points[i];
    const Point2& prev = points.empty() ? walk->points[n - 1] : points.back();
    const Point2& next = walk->points[(i + 1) % n];
    const double h = DistToSegment(v, prev, next);
    const double flat = std::max(tolerance * 0x1p-30, 0x1p-46 * MaxAbs(v));
    if (!dropped && i > 0 && i + 1 < n && h <= flat && Orientation(prev, next, v) >= 0) {
      added = std::max(added, h);
      dropped = true;
      continue;
    }
    dropped = false;
    points.push_back(v);
    pieces.push_back(walk->pieces[i]);
  }
  walk->points = std::move(points);
  walk->pieces = std::move(pieces);
  walk->bound += added;
}

// A ring's walk with the region on its left: counter-clockwise for the outer
// ring, clockwise for a hole (the ring reversed when its walk's area says
// otherwise). Also the ring's degree and weight ratio, for the margin.
Result<Walk> RingWalk(const CurvedRing& ring, bool hole, double tolerance, std::size_t max_vertices,
                      int input_id, int* degree, double* ratio) {
  std::vector<std::pair<Bezier2, int>> segs;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    for (Bezier2& b : PieceSegments(ring[i])) {
      *degree = std::max(*degree, b.degree());
      if (b.rational()) {
        const auto [lo, hi] = std::minmax_element(b.weights.begin(), b.weights.end());
        *ratio = std::max(*ratio, *hi / *lo);
      }
      segs.emplace_back(std::move(b), static_cast<int>(i));
    }
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    Walk walk;
    for (const auto& [seg, piece] : segs) {
      if (auto e = AddSegment(seg, piece, tolerance, max_vertices, input_id, &walk)) return *e;
    }
    if (walk.points.size() >= 3 && (SignedArea(walk.points) > 0) != hole) {
      DropFlatVertices(tolerance, &walk);
      return walk;
    }
    if (attempt == 1) return walk;  // no area either way: ValidatePolygon names it
    std::reverse(segs.begin(), segs.end());
    for (auto& [seg, piece] : segs) seg = Reversed(std::move(seg));
  }
  return Walk{};
}

}  // namespace

Result<ConservativeCurved> ConservativeCurvedPolygon(const CurvedPolygon2& polygon,
                                                     double tolerance, double magnitude,
                                                     std::size_t max_vertices, int input_id) {
  ConservativeCurved out;
  PolygonWithHoles walked;
  int degree = 1;
  double ratio = 1;
  std::size_t left = max_vertices;
  for (int r = -1; r < static_cast<int>(polygon.holes.size()); ++r) {
    const CurvedRing& ring = r < 0 ? polygon.outer : polygon.holes[r];
    Result<Walk> walk = RingWalk(ring, r >= 0, tolerance, left, input_id, &degree, &ratio);
    if (!walk.ok()) return walk.error();
    left -= walk.value().points.size();
    out.bound = std::max(out.bound, walk.value().bound);
    out.piece_of_vertex.push_back(walk.value().pieces);
    (r < 0 ? walked.outer : walked.holes.emplace_back()) = std::move(walk.value().points);
  }
  auto valid = ValidatePolygon(walked, input_id);
  if (!valid.ok()) {
    Error e = valid.error();
    for (Location& at : e.locations) {
      const std::size_t ring = at.ring == Location::kOuterRing ? 0 : at.ring + 1;
      if (ring < out.piece_of_vertex.size() && at.vertex >= 0 &&
          at.vertex < static_cast<int>(out.piece_of_vertex[ring].size())) {
        at.vertex = out.piece_of_vertex[ring][at.vertex];
      }
    }
    e.message = "at tolerance " + Num(tolerance) + ", the pieces' polygon: " + e.message;
    return e;
  }
  out.polygon = std::move(valid).value();
  const Box2 box = BoundingBox(out.polygon.outer);
  magnitude = std::max(
      {magnitude, std::fabs(box.x0), std::fabs(box.x1), std::fabs(box.y0), std::fabs(box.y1)});
  out.margin = (8.0 * degree + 16) * 0x1p-52 * magnitude * ratio;
  return out;
}

namespace {

// The polygon with f applied to every point (line ends, arc centres, control
// points) and every arc's start angle moved by `turn`.
template <class F>
CurvedPolygon2 MapPoints(const CurvedPolygon2& polygon, F f, double turn) {
  CurvedPolygon2 out = polygon;
  auto map_ring = [&](CurvedRing& ring) {
    for (CurvePiece& p : ring) {
      p.a = f(p.a), p.b = f(p.b), p.center = f(p.center);
      p.start += turn;
      for (Point2& q : p.spline.points) q = f(q);
    }
  };
  map_ring(out.outer);
  for (CurvedRing& h : out.holes) map_ring(h);
  return out;
}

}  // namespace

CurvedPolygon2 TranslatedCurved(const CurvedPolygon2& polygon, Vector2 t) {
  return MapPoints(
      polygon,
      [&](Point2 p) {
        return Point2{p.x + t.x, p.y + t.y};
      },
      0.0);
}

CurvedPolygon2 NegatedCurved(const CurvedPolygon2& polygon) {
  return MapPoints(
      polygon,
      [](Point2 p) {
        return Point2{-p.x, -p.y};
      },
      std::numbers::pi);
}

CurvedPolygon2 TurnedCurved(const CurvedPolygon2& polygon, Point2 about, double c, double s) {
  return MapPoints(
      polygon,
      [&](Point2 p) {
        const double x = p.x - about.x, y = p.y - about.y;
        return Point2{about.x + c * x - s * y, about.y + s * x + c * y};
      },
      std::atan2(s, c));
}

std::vector<Point2> CurvedHullPoints(const CurvedPolygon2& polygon) {
  std::vector<Point2> out;
  auto add_ring = [&](const CurvedRing& ring) {
    for (const CurvePiece& p : ring) {
      switch (p.kind) {
        case CurvePiece::Kind::kLine:
          out.push_back(p.a), out.push_back(p.b);
          break;
        case CurvePiece::Kind::kArc:  // the arc's box
          for (double dx : {-p.radius, p.radius}) {
            for (double dy : {-p.radius, p.radius})
              out.push_back({p.center.x + dx, p.center.y + dy});
          }
          break;
        case CurvePiece::Kind::kBSpline:
          out.insert(out.end(), p.spline.points.begin(), p.spline.points.end());
          break;
      }
    }
  };
  add_ring(polygon.outer);
  for (const CurvedRing& h : polygon.holes) add_ring(h);
  return out;
}

Box2 CurvedBox(const CurvedPolygon2& polygon) { return BoundingBox(CurvedHullPoints(polygon)); }

std::size_t CurvedControlPoints(const CurvedPolygon2& polygon) {
  std::size_t n = 0;
  auto add_ring = [&](const CurvedRing& ring) {
    for (const CurvePiece& p : ring) {
      n += p.kind == CurvePiece::Kind::kLine      ? 2
           : p.kind == CurvePiece::Kind::kBSpline ? p.spline.points.size()
                                                  : 3 * ArcSegmentCount(p.sweep);
    }
  };
  add_ring(polygon.outer);
  for (const CurvedRing& h : polygon.holes) add_ring(h);
  return n;
}

}  // namespace cspace::geometry
