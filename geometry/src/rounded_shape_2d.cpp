#include "cspace/geometry/rounded_shape_2d.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/convex_hull_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"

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

Error CheckedPoint(const Point2& p, int input_id, bool* ok) {
  *ok = false;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    return ShapeError(Status::kNonFiniteCoordinate, "a coordinate is not finite", input_id);
  }
  if (MaxAbs(p) > kMaxCoordinate) {
    return ShapeError(Status::kCoordinateTooLarge, "a coordinate exceeds 1e100", input_id);
  }
  *ok = true;
  return {};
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

RoundedShape2 Negated(const RoundedShape2& shape) {
  RoundedShape2 out = shape;
  auto negate = [](Ring& ring) {
    for (Point2& p : ring) p = {-p.x, -p.y};
  };
  negate(out.polygon.outer);
  for (Ring& h : out.polygon.holes) negate(h);
  out.a = {-shape.a.x, -shape.a.y};
  out.b = {-shape.b.x, -shape.b.y};
  return out;
}

double RoundingMargin(double magnitude) { return std::max(magnitude * 0x1p-49, 0x1p-1000); }

double ShapeMagnitude(const RoundedShape2& shape) {
  double m = 0;
  if (shape.core == RoundedShape2::Core::kPolygon) {
    for (const Point2& p : shape.polygon.outer) m = std::max(m, MaxAbs(p));
  } else {
    m = std::max(MaxAbs(shape.a),
                 shape.core == RoundedShape2::Core::kSegment ? MaxAbs(shape.b) : 0);
  }
  return m + shape.radius;
}

double ShapeExtent(const std::vector<RoundedShape2>& shapes) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const RoundedShape2& s : shapes) {
    auto grow = [&](const Point2& p) {
      x0 = std::min(x0, p.x - s.radius), x1 = std::max(x1, p.x + s.radius);
      y0 = std::min(y0, p.y - s.radius), y1 = std::max(y1, p.y + s.radius);
    };
    if (s.core == RoundedShape2::Core::kPolygon) {
      for (const Point2& p : s.polygon.outer) grow(p);
    } else {
      grow(s.a);
      grow(s.b);
    }
  }
  return x1 >= x0 ? std::max(x1 - x0, y1 - y0) : 0.0;
}

Result<ConservativePolygon2> ConservativePolygon(const RoundedShape2& shape, double tolerance,
                                                 double magnitude, const MinkowskiOptions& options,
                                                 int input_id) {
  using Core = RoundedShape2::Core;
  if (!std::isfinite(shape.radius)) {
    return ShapeError(Status::kNonFiniteCoordinate, "the radius is not finite", input_id);
  }
  if (shape.radius < 0) return ShapeError(Status::kZeroArea, "the radius is below 0", input_id);
  if (shape.radius > kMaxRadius) {
    return ShapeError(Status::kCoordinateTooLarge, "the radius exceeds 1e60", input_id);
  }
  if (shape.core != Core::kPolygon) {
    bool ok = false;
    for (const Point2& p : {shape.a, shape.b}) {
      Error e = CheckedPoint(p, input_id, &ok);
      if (!ok) return e;
    }
    if (shape.radius == 0) {
      return ShapeError(Status::kZeroArea, "a disk or capsule needs a radius above 0", input_id);
    }
  }
  if (shape.radius == 0) return ConservativePolygon2{shape.polygon, 0.0, 0};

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
  out.bound = disk.value().outer - shape.radius + margin;
  out.disk_vertices = disk.value().ring.size();
  if (shape.core == Core::kPolygon) {
    auto core = ValidatePolygon(shape.polygon, input_id);
    if (!core.ok()) return core.error();
    auto sum = MinkowskiSum(core.value(), PolygonWithHoles{disk.value().ring, {}}, options);
    if (!sum.ok()) return sum.error();
    if (sum.value().polygons.size() != 1) {
      return ShapeError(Status::kPrecisionExceeded,
                        "the rounded polygon came out as " +
                            std::to_string(sum.value().polygons.size()) +
                            " pieces once rounded to doubles",
                        input_id);
    }
    out.polygon = std::move(sum.value().polygons.front());
    return out;
  }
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
