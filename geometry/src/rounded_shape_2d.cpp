#include "cspace/geometry/rounded_shape_2d.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/convex_hull_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "interior_prune_2d.h"
#include "winding_trim.h"

namespace cspace::geometry {
namespace {

constexpr double kUlp = 0x1p-52;  // relative spacing of doubles

// A number as a message shows it: 6 significant digits.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

Error ShapeError(Status status, std::string message, int input_id) {
  return Error{status, std::move(message), {Location{input_id, Location::kWholeInput, -1}}};
}

// Whether the line through p and q passes at distance >= r from the origin,
// with the origin on its left: cross(p, q) > 0 and cross(p, q)^2 >= r^2 |q - p|^2,
// in exact arithmetic on the doubles given.
bool EdgeClearsDisk(const Point2& p, const Point2& q, double r) {
  const CGAL::Mpzf cross = CGAL::Mpzf(p.x) * q.y - CGAL::Mpzf(p.y) * q.x;
  if (!(cross > CGAL::Mpzf(0))) return false;
  const CGAL::Mpzf dx = CGAL::Mpzf(q.x) - p.x, dy = CGAL::Mpzf(q.y) - p.y;
  const CGAL::Mpzf r2 = CGAL::Mpzf(r) * r;
  return !(cross * cross < r2 * (dx * dx + dy * dy));
}

// The four quadrants of a polygon symmetric in both axes, counter-clockwise,
// from the first quadrant's vertices in increasing angle.
Ring MirrorQuadrants(const std::vector<Point2>& q1) {
  Ring ring;
  ring.reserve(4 * q1.size());
  for (const Point2& p : q1) ring.push_back(p);
  for (auto it = q1.rbegin(); it != q1.rend(); ++it) ring.push_back({-it->x, it->y});
  for (const Point2& p : q1) ring.push_back({-p.x, -p.y});
  for (auto it = q1.rbegin(); it != q1.rend(); ++it) ring.push_back({it->x, -it->y});
  return ring;
}

// Whether the ring is convex and counter-clockwise at every vertex, and its
// edges all clear the disk of radius r. By the ring's symmetry only the
// first quadrant's edges and the two that cross an axis into it need the
// disk test: a reflection in an axis keeps an edge's distance from the origin.
bool ContainsDisk(const Ring& ring, std::size_t quadrant, double r) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (Orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) <= 0) return false;
  }
  for (std::size_t j = 0; j + 1 < quadrant; ++j) {
    if (!EdgeClearsDisk(ring[j], ring[j + 1], r)) return false;
  }
  return EdgeClearsDisk(ring[quadrant - 1], ring[quadrant], r) &&
         EdgeClearsDisk(ring[n - 1], ring[0], r);
}

double MaxAbs(const Point2& p) { return std::max(std::fabs(p.x), std::fabs(p.y)); }

// The offset curve of a ring (material on its left) at distance `radius`,
// its arcs replaced by polylines that keep winding numbers at least the
// exact curve's. By Lee, Kim & Elber's convolution rules (§3.3.2) a ring (+)
// a circle is: each edge translated along its outward normal by the radius,
// and at each vertex the circle's arc over the vertex's normal cone, about
// the vertex. At a convex vertex the arc is replaced by a polyline on
// tangents of the circle, pieces of at most `step` radians (so outside the
// circle: the winding numbers it sweeps over go up by one); at a reflex
// vertex, where the arc runs backwards, by the two radii through the vertex
// (as Chen & McMains, "Polygon Offsetting by Computing Winding Numbers",
// 2005; the sector swept also goes up by one). Vertices are computed in
// doubles, each within about 2 ulps of its place: the radius carries the
// rounding margin for that. O(n + arc pieces).
struct OffsetCurve {
  Ring ring;
  // spoke[k]: edge ring[k] -> ring[k + 1] is a radius at a reflex vertex that
  // the reduced curve may leave out (see OffsetCycle).
  std::vector<char> spoke;
};

// Bytes of an offset curve's vertex: the point and its spoke flag.
constexpr std::size_t kCurveVertexBytes = sizeof(Point2) + 1;

// Errors, decided once the vertices are counted and before any is made (no
// location: the caller names the shape): Limit::kConvolutionSegments past
// `limit` vertices (what is left of options.max_convolution_segments),
// TakeMemory's when options.memory refuses them.
Result<OffsetCurve> OffsetCycle(const Ring& ring, double radius, double step, std::size_t limit,
                                const MinkowskiOptions& options) {
  const std::size_t n = ring.size();
  std::vector<Point2> normal(n);  // outward unit normal of edge i, as (x, y)
  std::vector<double> angle(n);   // its polar angle
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    normal[i] = {(b.y - a.y) / len, -(b.x - a.x) / len};
    angle[i] = std::atan2(normal[i].y, normal[i].x);
  }
  std::vector<int> turn(n);      // at vertex i + 1, the end of edge i
  std::vector<double> sweep(n);  // the arc's angle there, when convex
  double vertices = 0;
  for (std::size_t i = 0; i < n; ++i) {
    turn[i] = Orientation(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]);
    vertices += turn[i] > 0 ? 0 : 3;
    if (turn[i] <= 0) continue;
    sweep[i] = angle[(i + 1) % n] - angle[i];
    if (sweep[i] < 0) sweep[i] += 2 * std::numbers::pi;
    vertices += std::max(1.0, std::ceil(sweep[i] / step));
  }
  if (vertices > static_cast<double>(limit)) {
    return Error{Status::kLimitExceeded,
                 "the offset curve has more than " +
                     std::to_string(options.max_convolution_segments) +
                     " segments at this tolerance",
                 {},
                 Limit::kConvolutionSegments};
  }
  const std::size_t bytes = static_cast<std::size_t>(vertices) * kCurveVertexBytes;
  if (auto refused = TakeMemory(options.memory, bytes, options.deadline)) return *refused;
  OffsetCurve curve;
  Ring& out = curve.ring;
  out.reserve(static_cast<std::size_t>(vertices));
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    const Point2& nu = normal[i];
    // An edge between convex vertices needs no endpoints of its own: the
    // tangent polylines at both ends start and end on its offset line.
    if (turn[(i + n - 1) % n] <= 0) out.push_back({a.x + radius * nu.x, a.y + radius * nu.y});
    if (turn[i] <= 0) out.push_back({b.x + radius * nu.x, b.y + radius * nu.y});
    if (turn[i] < 0) {
      // At a reflex corner the two offset edges overlap by about radius x
      // angle and cross radius (1 - cos angle) inside each other's line.
      // When that depth is not far above their coordinates' rounding (a
      // nearly straight corner, or a radius far below the edges) they may
      // miss each other, and without the radii the reduced curve would open
      // there onto the outside. There the radii stay in the reduced curve:
      // they close it, and their left sides, the thin wedge between them,
      // lie within the radius of b.
      const Point2& m = normal[(i + 1) % n];
      const double depth = radius * (1 - (nu.x * m.x + nu.y * m.y));
      const double size = std::max(std::fabs(b.x), std::fabs(b.y)) + radius;
      const bool near_straight = depth <= 0x1p-40 * size;
      curve.spoke.resize(out.size() + 1);
      curve.spoke[out.size() - 1] = curve.spoke[out.size()] = !near_straight;  // into b, out of it
      out.push_back(b);
    }
    if (turn[i] <= 0) continue;  // collinear: the next edge's offset starts here
    const double pieces = std::max(1.0, std::ceil(sweep[i] / step));
    const double half = sweep[i] / (2 * pieces);
    const double rho = radius / std::cos(half);
    for (double j = 0; j < pieces; ++j) {
      const double t = angle[i] + (2 * j + 1) * half;
      out.push_back({b.x + rho * std::cos(t), b.y + rho * std::sin(t)});
    }
  }
  curve.spoke.resize(out.size());
  return curve;
}

// Holes of a validated polygon that no disk of radius `radius` fits in: area
// at most pi radius^2 (with a margin towards filling). Filling one adds only
// points within `radius` of the polygon's boundary (its inradius is below
// radius), and with the rest no disk of the offset can hold a whole hole, so
// winding numbers count the components of polygon n disk (Lee, Kim & Elber
// §3: the winding theory for objects whose holes are large enough).
PolygonWithHoles FillHolesBelow(const PolygonWithHoles& p, double radius) {
  PolygonWithHoles out{p.outer, {}};
  const double disk = std::numbers::pi * radius * radius * (1 + 1e-9);
  for (const Ring& h : p.holes) {
    if (std::fabs(SignedArea(h)) > disk) out.holes.push_back(h);
  }
  return out;
}

Error OffsetPastDeadline() { return Error{Status::kCancelled, "the deadline passed", {}}; }

// The winding >= 1 region of the offset curves, as MinkowskiSum trims a
// convolution: the arrangement is built from the curves without their
// radii at reflex vertices (those lie in the sum's interior, within the
// radius of their vertex), less the segments certified interior by
// translates of the core by points of the disk (the disk polygon scaled
// by `shrink` < 1 into the disk itself); the full curves decide the faces
// the rest leaves open (TrimReduced). Every face left of an offset edge or a
// tangent piece is inside: it is within the radius of the core, or in the
// lune a tangent piece sweeps, where the winding number is one more.
Result<PolygonSet> TrimOffset(const PolygonWithHoles& core, const std::vector<OffsetCurve>& curves,
                              const Ring& disk, double shrink, const MinkowskiOptions& options) {
  // Millions of segments at fine tolerances: made in place, and the deadline
  // checked as they are (every 2^16, counted over all the curves).
  std::size_t total = 0;
  for (const OffsetCurve& c : curves) total += c.ring.size();
  // Both lists, and the full one's row index.
  const std::size_t bytes = total * (2 * sizeof(internal::OrientedSegment) + 16);
  if (auto refused = TakeMemory(options.memory, bytes, options.deadline)) return *refused;
  std::vector<internal::OrientedSegment> reduced, full;
  full.reserve(total);
  reduced.reserve(total);
  std::size_t made = 0;
  for (const OffsetCurve& c : curves) {
    for (std::size_t k = 0; k < c.ring.size(); ++k) {
      if ((++made & 0xffff) == 0 && options.deadline.Expired()) return OffsetPastDeadline();
      const Point2& u = c.ring[k];
      const Point2& v = c.ring[(k + 1) % c.ring.size()];
      if (u == v) continue;
      const internal::OrientedSegment s{internal::FromPoint(u), internal::FromPoint(v)};
      full.push_back(s);
      if (!c.spoke[k]) reduced.push_back(s);
    }
  }
  Ring inscribed;
  for (const Point2& u : disk) inscribed.push_back({u.x * shrink * 0.999, u.y * shrink * 0.999});
  std::vector<const Ring*> rings_core = {&core.outer};
  for (const Ring& h : core.holes) rings_core.push_back(&h);
  internal::PruneInteriorSegments(rings_core, {&inscribed}, options.prune_budget, options.deadline,
                                  reduced, internal::PruneBands(reduced.size(), options.threads));
  if (options.deadline.Expired()) return OffsetPastDeadline();
  MinkowskiStats stats;
  internal::FullConvolution curves_full;
  curves_full.AddSegments(std::move(full));
  return internal::TrimSegments(reduced, &curves_full, options, &stats);
}

}  // namespace

Result<DiskPolygon> CircumscribedDisk(double inner, double outer, std::size_t max_vertices) {
  CSPACE_ASSERT(inner > 0 && inner < outer && outer <= kMaxRadius);
  // Vertices are placed at inner / cos(pi / n) times (1 + kSlack): far above
  // their rounding (an ulp or two), so the exact test passes at once; a
  // failure widens the slack.
  constexpr double kSlack = 0x1p-40;
  const double target = outer / (1 + 64 * kSlack);
  const double delta = (target - inner) / target;  // 1 - cos(pi / n) at the most
  if (!(delta > 256 * kUlp)) {
    return Error{Status::kPrecisionExceeded,
                 "the tolerance is too small for doubles at this radius: " + Num(outer - inner) +
                     " between radius " + Num(inner) +
                     " and the bound leaves no room for a circumscribed polygon",
                 {}};
  }
  // acos(1 - delta) = 2 asin(sqrt(delta / 2)), without the cancellation.
  const double step = 2 * std::asin(std::sqrt(delta / 2));
  const double sides = std::ceil(std::numbers::pi / step);
  if (!(sides <= static_cast<double>(max_vertices))) {
    return Error{Status::kLimitExceeded,
                 "a circumscribed disk polygon within the tolerance needs " +
                     std::to_string(static_cast<long long>(sides)) + " sides; the limit is " +
                     std::to_string(max_vertices),
                 {},
                 Limit::kDiskVertices};
  }
  const std::size_t quadrant = std::max<std::size_t>(1, (static_cast<std::size_t>(sides) + 3) / 4);
  const double n = 4.0 * static_cast<double>(quadrant);
  for (double slack = kSlack; slack <= 64 * kSlack; slack *= 4) {
    const double radius = inner / std::cos(std::numbers::pi / n) * (1 + slack);
    std::vector<Point2> q1;
    for (std::size_t j = 0; j < quadrant; ++j) {
      const double theta = (2.0 * static_cast<double>(j) + 1) * std::numbers::pi / n;
      q1.push_back({radius * std::cos(theta), radius * std::sin(theta)});
    }
    DiskPolygon out{MirrorQuadrants(q1), inner, 0.0};
    if (!ContainsDisk(out.ring, quadrant, inner)) continue;
    for (const Point2& p : q1) out.outer = std::max(out.outer, std::hypot(p.x, p.y));
    out.outer *= 1 + 4 * kUlp;  // hypot's rounding, upward
    CSPACE_ASSERT(out.outer <= outer);
    return out;
  }
  return Error{Status::kPrecisionExceeded,
               "no circumscribed polygon of the disk of radius " + Num(inner) +
                   " passed the exact containment test",
               {}};
}

RoundedShape2 Translated(const RoundedShape2& shape, Vector2 t) {
  if (t.x == 0 && t.y == 0) return shape;
  RoundedShape2 out = shape;
  out.polygon = Translate(shape.polygon, t);
  out.a = shape.a + t;
  out.b = shape.b + t;
  if (shape.core == RoundedShape2::Core::kCurved)
    out.curved_core = TranslatedCurved(shape.curved_core, t);
  return out;
}

RoundedShape2 Negated(const RoundedShape2& shape) {
  RoundedShape2 out = shape;
  out.polygon = ReflectAboutReference(shape.polygon, {0, 0});
  out.a = {-shape.a.x, -shape.a.y};
  out.b = {-shape.b.x, -shape.b.y};
  if (shape.core == RoundedShape2::Core::kCurved)
    out.curved_core = NegatedCurved(shape.curved_core);
  return out;
}

CurvedPolygon2 ShapeBoundary(const RoundedShape2& shape) {
  using Core = RoundedShape2::Core;
  CSPACE_ASSERT(shape.radius == 0 || shape.core == Core::kPoint || shape.core == Core::kSegment);
  CurvedPolygon2 out;
  if (shape.core == Core::kCurved) return shape.curved_core;
  if (shape.core == Core::kPolygon) {
    out.outer = LineRing(shape.polygon.outer);
    for (const Ring& h : shape.polygon.holes) out.holes.push_back(LineRing(h));
    return out;
  }
  const double r = shape.radius;
  const Vector2 d = shape.b - shape.a;
  if (shape.core == Core::kPoint || (d.x == 0 && d.y == 0)) {
    out.outer = {ArcPiece(shape.a, r, 0, 2 * std::numbers::pi)};
    return out;
  }
  // From a's right side along the segment, round b, back, round a.
  const double right = std::atan2(-d.x, d.y);  // the direction of -n
  const double len = std::hypot(d.x, d.y);
  const Vector2 n{-d.y / len * r, d.x / len * r}, m{-n.x, -n.y};  // left and right, length r
  out.outer = {LinePiece(shape.a + m, shape.b + m), ArcPiece(shape.b, r, right, std::numbers::pi),
               LinePiece(shape.b + n, shape.a + n),
               ArcPiece(shape.a, r, right + std::numbers::pi, std::numbers::pi)};
  return out;
}

double RoundingMargin(double magnitude) { return std::max(magnitude * 0x1p-49, 0x1p-1000); }

double ShapeMagnitude(const RoundedShape2& shape) {
  double m = 0;
  if (shape.core == RoundedShape2::Core::kPolygon) {
    for (const Point2& p : shape.polygon.outer) m = std::max(m, MaxAbs(p));
  } else if (shape.core == RoundedShape2::Core::kCurved) {
    for (const Point2& p : CurvedHullPoints(shape.curved_core)) m = std::max(m, MaxAbs(p));
  } else {
    m = std::max(MaxAbs(shape.a),
                 shape.core == RoundedShape2::Core::kSegment ? MaxAbs(shape.b) : 0);
  }
  return m + shape.radius;
}

Box2 ShapeBox(const RoundedShape2& s) {
  const Box2 b = s.core == RoundedShape2::Core::kPolygon  ? BoundingBox(s.polygon.outer)
                 : s.core == RoundedShape2::Core::kCurved ? CurvedBox(s.curved_core)
                                                          : BoundingBox(Ring{s.a, s.b});
  return {b.x0 - s.radius, b.y0 - s.radius, b.x1 + s.radius, b.y1 + s.radius};
}

Result<RoundedShape2> ValidateShape(const RoundedShape2& shape, int input_id) {
  using Core = RoundedShape2::Core;
  if (!std::isfinite(shape.radius)) {
    return ShapeError(Status::kNonFiniteCoordinate, "the radius is not finite", input_id);
  }
  if (shape.radius < 0) return ShapeError(Status::kZeroArea, "the radius is below 0", input_id);
  if (shape.radius > kMaxRadius) {
    return ShapeError(Status::kCoordinateTooLarge, "the radius exceeds 1e60", input_id);
  }
  if (shape.core == Core::kPolygon) {
    auto core = ValidatePolygon(shape.polygon, input_id);
    if (!core.ok()) return core.error();
    return MakeRoundedPolygon(std::move(core).value(), shape.radius);
  }
  if (shape.core == Core::kCurved) {
    auto core = ValidateCurvedPolygon(shape.curved_core, input_id);
    if (!core.ok()) return core.error();
    return shape;
  }
  for (const Point2& p : {shape.a, shape.b}) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return ShapeError(Status::kNonFiniteCoordinate, "a coordinate is not finite", input_id);
    }
    if (MaxAbs(p) > kMaxCoordinate) {
      return ShapeError(Status::kCoordinateTooLarge, "a coordinate exceeds 1e100", input_id);
    }
  }
  if (shape.radius == 0) {
    return ShapeError(Status::kZeroArea, "a disk or capsule needs a radius above 0", input_id);
  }
  return shape;
}

namespace {

// A curved core: half the tolerance to its polygon (ConservativeCurvedPolygon),
// which contains the region once grown by its rounding margin; the rest to
// that polygon grown by the radius plus the margin (the polygon-core offset).
// The bounds add: every point is within the polygon's bound plus the margin
// of the region, and the offset's bound of the grown polygon.
Result<ConservativePolygon2> CurvedCorePolygon(const RoundedShape2& shape, double tolerance,
                                               double magnitude, const MinkowskiOptions& options,
                                               int input_id) {
  const auto t0 = std::chrono::steady_clock::now();
  auto valid = ValidateShape(shape, input_id);
  if (!valid.ok()) return valid.error();
  const double validate_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  auto poly = ConservativeCurvedPolygon(shape.curved_core, tolerance / 2,
                                        std::max(magnitude, ShapeMagnitude(shape)),
                                        options.max_convolution_segments, input_id);
  if (!poly.ok()) return poly.error();
  const ConservativeCurved& p = poly.value();
  auto grown = ConservativePolygon(MakeRoundedPolygon(p.polygon, shape.radius + p.margin),
                                   tolerance - p.bound - p.margin, magnitude, options, input_id);
  if (!grown.ok()) return grown.error();
  ConservativePolygon2 out = std::move(grown).value();
  out.bound += p.bound + p.margin;
  out.offset = {};  // an offset of the curve's polygon, not of the shape
  out.validate_ms += validate_ms;
  return out;
}

}  // namespace

Result<ConservativePolygon2> ConservativePolygon(const RoundedShape2& input, double tolerance,
                                                 double magnitude, const MinkowskiOptions& options,
                                                 int input_id) {
  using Core = RoundedShape2::Core;
  if (input.core == Core::kPolygon && input.radius == 0) {
    ConservativePolygon2 out;
    out.polygon = input.polygon;
    return out;
  }
  if (input.core == Core::kCurved) {
    return CurvedCorePolygon(input, tolerance, magnitude, options, input_id);
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto valid = ValidateShape(input, input_id);
  if (!valid.ok()) return valid.error();
  const RoundedShape2& shape = valid.value();
  const double validate_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  const double margin = RoundingMargin(std::max(magnitude, ShapeMagnitude(shape)));
  const double inner = shape.radius + margin;
  const double outer = shape.radius + tolerance - margin;
  if (!(outer > inner * (1 + 512 * kUlp)) || outer > kMaxRadius) {
    return ShapeError(Status::kPrecisionExceeded,
                      "the tolerance " + Num(tolerance) +
                          " is not above twice the rounding margin " + Num(margin) +
                          " of doubles at this magnitude; ask for a larger tolerance",
                      input_id);
  }
  auto disk = CircumscribedDisk(inner, outer, options.max_disk_vertices);
  if (!disk.ok()) {
    Error e = disk.error();
    e.locations = {Location{input_id, Location::kWholeInput, -1}};
    return e;
  }
  ConservativePolygon2 out;
  out.validate_ms = validate_ms;
  out.bound = disk.value().outer - shape.radius + margin;
  out.disk_vertices = disk.value().ring.size();
  if (shape.core == Core::kPolygon) {
    // Edges offset by exactly `inner`, arcs by pieces of the disk polygon's
    // angle: its vertices' radius, disk.outer, bounds theirs.
    const double step = 2 * std::numbers::pi / static_cast<double>(out.disk_vertices);
    const PolygonWithHoles filled = FillHolesBelow(shape.polygon, outer);
    out.offset = MakeRoundedPolygon(filled, shape.radius);
    // The curves' vertices are the convolution's segments: the same budget.
    std::size_t left = options.max_convolution_segments;
    std::vector<const Ring*> rings = {&filled.outer};
    for (const Ring& h : filled.holes) rings.push_back(&h);
    std::vector<OffsetCurve> curves;
    for (const Ring* r : rings) {
      auto curve = OffsetCycle(*r, inner, step, left, options);
      if (!curve.ok()) {
        Error e = curve.error();
        if (e.status != Status::kCancelled) e.locations = {{input_id, Location::kWholeInput, -1}};
        return e;
      }
      curves.push_back(std::move(curve).value());
      left -= curves.back().ring.size();
      if (options.deadline.Expired()) return OffsetPastDeadline();
    }
    // A convex core's curve is convex and simple but for rounding: taken as
    // it is when it validates, in O(n).
    if (filled.holes.empty() && IsConvex(filled.outer)) {
      auto simple = ValidatePolygon(PolygonWithHoles{curves[0].ring, {}});
      if (simple.ok()) {
        out.polygon = std::move(simple).value();
        return out;
      }
    }
    auto region = TrimOffset(filled, curves, disk.value().ring, inner / outer, options);
    if (!region.ok()) return region.error();
    if (region.value().size() != 1) {
      return ShapeError(Status::kPrecisionExceeded,
                        "the rounded polygon came out as " + std::to_string(region.value().size()) +
                            " pieces once rounded to doubles",
                        input_id);
    }
    out.polygon = std::move(region.value().front());
    return out;
  }
  out.offset = shape;
  // A point or segment core: the hull of the disk polygon at each end. The
  // rounding of a + u is one of those RoundingMargin covers.
  std::vector<Point2> points;
  for (const Point2& u : disk.value().ring) {
    points.push_back({shape.a.x + u.x, shape.a.y + u.y});
    if (shape.core == Core::kSegment) points.push_back({shape.b.x + u.x, shape.b.y + u.y});
  }
  out.polygon.outer = ConvexHull2(std::move(points));
  if (out.polygon.outer.size() < 3) {
    return ShapeError(Status::kPrecisionExceeded,
                      "the disk is too small to keep its shape this far from the origin", input_id);
  }
  return out;
}

}  // namespace cspace::geometry
