#include "cspace/server/json_codec.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "json_document.h"

namespace cspace::server {
namespace {

const char* TypeName(const Json& j) { return j.is_number() ? "number" : j.type_name(); }

std::string LocationPointer(const geometry::Location& at, const std::string& polygon) {
  std::string p = polygon;
  if (at.ring == geometry::Location::kWholeInput) return p;
  if (at.ring == geometry::Location::kOuterRing) {
    p.append("/outer");
  } else {
    p.append("/holes/").append(std::to_string(at.ring));
  }
  if (at.vertex >= 0) p.append("/").append(std::to_string(at.vertex));
  return p;
}

}  // namespace

ObjectReader::ObjectReader(const Json& object, std::string pointer)
    : object_(object), pointer_(std::move(pointer)) {
  if (!object_.is_object()) {
    throw SchemaViolation(pointer_, std::string("expected an object, got ") + TypeName(object_));
  }
}

const Json* ObjectReader::Optional(const char* key) {
  read_.emplace_back(key);
  auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

const Json& ObjectReader::Required(const char* key) {
  const Json* j = Optional(key);
  if (j == nullptr)
    throw SchemaViolation(PointerTo(key), std::string("missing required field \"") + key + "\"");
  return *j;
}

void ObjectReader::Finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(read_.begin(), read_.end(), it.key()) == read_.end()) {
      throw SchemaViolation(pointer_ + "/" + EscapePointerToken(it.key()),
                            "unknown field \"" + it.key() + "\"");
    }
  }
}

double DecodeNumber(const Json& j, const std::string& pointer) {
  if (!j.is_number()) {
    throw SchemaViolation(pointer, std::string("expected a number, got ") + TypeName(j));
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw SchemaViolation(pointer, "number is not finite");
  return v;
}

bool DecodeBool(const Json& j, const std::string& pointer) {
  if (!j.is_boolean()) {
    throw SchemaViolation(pointer, std::string("expected a boolean, got ") + TypeName(j));
  }
  return j.get<bool>();
}

geometry::Point2 DecodePoint2(const Json& j, const std::string& pointer) {
  if (!j.is_array() || j.size() != 2) {
    throw SchemaViolation(pointer, "expected a point [x, y]");
  }
  return {DecodeNumber(j[0], pointer + "/0"), DecodeNumber(j[1], pointer + "/1")};
}

std::vector<geometry::Point2> DecodePoints2(const Json& list, const std::string& pointer) {
  std::vector<geometry::Point2> out;
  out.reserve(ListSize(list));
  const bool packed = IsPackedPoints(list);
  for (std::size_t i = 0; i < ListSize(list); ++i) {
    // A packed point of the right dimension is numbers, and JSON numbers are
    // finite; any other is decoded as parsed, for the same error.
    if (packed && PackedPointDimension(list) == 2) {
      out.push_back({PackedCoordinate(list, i, 0), PackedCoordinate(list, i, 1)});
    } else {
      out.push_back(
          DecodePoint2(packed ? PackedPoint(list, i) : list[i], pointer + "/" + std::to_string(i)));
    }
  }
  return out;
}

namespace {

geometry::Ring DecodeRing(const Json& j, const std::string& pointer, std::size_t& budget) {
  if (!IsList(j)) {
    throw SchemaViolation(pointer, std::string("expected an array of points, got ") + TypeName(j));
  }
  const std::size_t n = ListSize(j);
  if (n < 3) {
    throw SchemaViolation(pointer, "a ring needs at least 3 vertices, got " + std::to_string(n));
  }
  if (n > budget) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "polygon has more vertices than the limit allows",
                  {{pointer, "too many vertices (limit reached at this ring)"}},
                  "too_many_vertices");
  }
  budget -= n;
  return DecodePoints2(j, pointer);
}

}  // namespace

namespace {

// {"outer": ring, "holes": [ring, ...]} of either kind of ring (point lists
// or pieces), decode_ring(json, pointer, budget) reading one.
template <class Polygon, class DecodeOne>
Polygon DecodeRings(const Json& j, const std::string& pointer, std::size_t max_vertices,
                    DecodeOne decode_ring) {
  ObjectReader reader(j, pointer);
  std::size_t budget = max_vertices;
  Polygon polygon;
  polygon.outer = decode_ring(reader.Required("outer"), reader.PointerTo("outer"), budget);
  if (const Json* holes = reader.Optional("holes")) {
    const std::string hp = reader.PointerTo("holes");
    if (!holes->is_array()) {
      throw SchemaViolation(hp, std::string("expected an array of rings, got ") + TypeName(*holes));
    }
    for (std::size_t h = 0; h < holes->size(); ++h) {
      polygon.holes.push_back(decode_ring((*holes)[h], hp + "/" + std::to_string(h), budget));
    }
  }
  reader.Finish();
  return polygon;
}

}  // namespace

geometry::PolygonWithHoles DecodePolygon(const Json& j, const std::string& pointer,
                                         std::size_t max_vertices) {
  return DecodeRings<geometry::PolygonWithHoles>(j, pointer, max_vertices, DecodeRing);
}

namespace {

double DecodeRadius(const Json& j, const std::string& pointer, bool zero_allowed) {
  const double r = DecodeNumber(j, pointer);
  if (r < 0 || (r == 0 && !zero_allowed)) {
    throw SchemaViolation(pointer, zero_allowed ? "radius must be >= 0" : "radius must be > 0");
  }
  if (r > geometry::kMaxRadius) throw SchemaViolation(pointer, "radius must be at most 1e60");
  return r;
}

}  // namespace

namespace {

// A ring of pieces: an array whose first element is an object (a point ring
// starts with a point).
bool IsCurvedRing(const Json& j) { return j.is_array() && !j.empty() && j[0].is_object(); }

bool IsCurvedPolygon(const Json& j) {
  if (!j.is_object()) return false;
  const auto outer = j.find("outer");
  if (outer != j.end() && IsCurvedRing(*outer)) return true;
  const auto holes = j.find("holes");
  if (holes == j.end() || !holes->is_array()) return false;
  return std::any_of(holes->begin(), holes->end(), [](const Json& h) { return IsCurvedRing(h); });
}

std::vector<double> DecodeNumbers(const Json& j, const std::string& pointer) {
  if (!j.is_array()) throw SchemaViolation(pointer, "expected an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    out.push_back(DecodeNumber(j[i], pointer + "/" + std::to_string(i)));
  }
  return out;
}

void Spend(std::size_t n, const std::string& pointer, std::size_t& budget) {
  if (n > budget) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "polygon has more vertices than the limit allows",
                  {{pointer, "too many vertices (limit reached at this piece)"}},
                  "too_many_vertices");
  }
  budget -= n;
}

// {"arc": {"center", "radius", "start", "end", "ccw"?}}: from start to end
// (radians) counter-clockwise (ccw, the default) or clockwise; equal angles
// make the full circle.
geometry::CurvePiece DecodeArc(const Json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  const geometry::Point2 center = DecodePoint2(r.Required("center"), r.PointerTo("center"));
  const double radius = DecodeNumber(r.Required("radius"), r.PointerTo("radius"));
  const double start = DecodeNumber(r.Required("start"), r.PointerTo("start"));
  const double end = DecodeNumber(r.Required("end"), r.PointerTo("end"));
  bool ccw = true;
  if (const Json* c = r.Optional("ccw")) ccw = DecodeBool(*c, r.PointerTo("ccw"));
  r.Finish();
  const double two_pi = 2 * std::numbers::pi;
  double sweep = std::fmod(end - start, two_pi);
  if (ccw && sweep <= 0) sweep += two_pi;
  if (!ccw && sweep >= 0) sweep -= two_pi;
  return geometry::ArcPiece(center, radius, start, sweep);
}

geometry::CurvePiece DecodeSpline(const Json& j, const std::string& pointer, std::size_t& budget) {
  ObjectReader r(j, pointer);
  geometry::BSpline2 s;
  const Json& degree = r.Required("degree");
  if (!degree.is_number_integer() || degree.get<long long>() < 1 || degree.get<long long>() > 16) {
    throw SchemaViolation(r.PointerTo("degree"), "expected an integer from 1 to 16");
  }
  s.degree = degree.get<int>();
  const Json& points = r.Required("points");
  if (!IsList(points)) throw SchemaViolation(r.PointerTo("points"), "expected an array of points");
  Spend(ListSize(points), r.PointerTo("points"), budget);
  s.points = DecodePoints2(points, r.PointerTo("points"));
  s.knots = DecodeNumbers(r.Required("knots"), r.PointerTo("knots"));
  if (const Json* w = r.Optional("weights")) s.weights = DecodeNumbers(*w, r.PointerTo("weights"));
  r.Finish();
  return geometry::SplinePiece(std::move(s));
}

geometry::CurvePiece DecodePiece(const Json& j, const std::string& pointer, std::size_t& budget) {
  ObjectReader r(j, pointer);
  geometry::CurvePiece piece;
  if (const Json* line = r.Optional("line")) {
    const std::string lp = r.PointerTo("line");
    if (!IsList(*line) || ListSize(*line) != 2) {
      throw SchemaViolation(lp, "expected a segment [[x, y], [x, y]]");
    }
    Spend(2, lp, budget);
    const std::vector<geometry::Point2> ends = DecodePoints2(*line, lp);
    piece = geometry::LinePiece(ends[0], ends[1]);
  } else if (const Json* arc = r.Optional("arc")) {
    Spend(3, r.PointerTo("arc"), budget);
    piece = DecodeArc(*arc, r.PointerTo("arc"));
  } else if (const Json* spline = r.Optional("bspline")) {
    piece = DecodeSpline(*spline, r.PointerTo("bspline"), budget);
  } else {
    throw SchemaViolation(pointer,
                          "expected a piece {\"line\": ...}, {\"arc\": ...} or {\"bspline\": ...}");
  }
  r.Finish();
  return piece;
}

geometry::CurvedRing DecodeCurvedRing(const Json& j, const std::string& pointer,
                                      std::size_t& budget) {
  if (!IsCurvedRing(j)) {
    throw SchemaViolation(pointer, "expected a ring of pieces (the other rings have pieces)");
  }
  geometry::CurvedRing ring;
  for (std::size_t i = 0; i < j.size(); ++i) {
    ring.push_back(DecodePiece(j[i], pointer + "/" + std::to_string(i), budget));
  }
  return ring;
}

// {"outer": [piece, ...], "holes": [[piece, ...], ...]}, every ring of pieces.
geometry::CurvedPolygon2 DecodeCurvedPolygon(const Json& j, const std::string& pointer,
                                             std::size_t max_vertices) {
  return DecodeRings<geometry::CurvedPolygon2>(j, pointer, max_vertices, DecodeCurvedRing);
}

}  // namespace

geometry::RoundedShape2 DecodeShape2(const Json& j, const std::string& pointer,
                                     std::size_t max_vertices, std::string* core_pointer) {
  *core_pointer = pointer;
  if (IsCurvedPolygon(j)) {
    return geometry::MakeCurvedShape(DecodeCurvedPolygon(j, pointer, max_vertices), 0);
  }
  if (!j.is_object() || j.contains("outer")) {
    return geometry::MakeRoundedPolygon(DecodePolygon(j, pointer, max_vertices), 0);
  }
  ObjectReader reader(j, pointer);
  geometry::RoundedShape2 shape;
  if (const Json* disk = reader.Optional("disk")) {
    geometry::Point2 center{0, 0};
    if (const Json* c = reader.Optional("center"))
      center = DecodePoint2(*c, reader.PointerTo("center"));
    shape = geometry::MakeDisk(center, DecodeRadius(*disk, reader.PointerTo("disk"), false));
  } else if (const Json* capsule = reader.Optional("capsule")) {
    const std::string cp = reader.PointerTo("capsule");
    if (!capsule->is_array() || capsule->size() != 2) {
      throw SchemaViolation(cp, "expected a segment [[x, y], [x, y]]");
    }
    shape = geometry::MakeCapsule(
        DecodePoint2((*capsule)[0], cp + "/0"), DecodePoint2((*capsule)[1], cp + "/1"),
        DecodeRadius(reader.Required("radius"), reader.PointerTo("radius"), false));
  } else if (const Json* polygon = reader.Optional("polygon")) {
    *core_pointer = reader.PointerTo("polygon");
    const double radius = DecodeRadius(reader.Required("radius"), reader.PointerTo("radius"), true);
    shape = IsCurvedPolygon(*polygon)
                ? geometry::MakeCurvedShape(
                      DecodeCurvedPolygon(*polygon, *core_pointer, max_vertices), radius)
                : geometry::MakeRoundedPolygon(DecodePolygon(*polygon, *core_pointer, max_vertices),
                                               radius);
  } else {
    throw SchemaViolation(pointer,
                          "expected a polygon {\"outer\": ...}, a disk {\"disk\": r}, a capsule "
                          "{\"capsule\": [a, b], \"radius\": r} or a rounded polygon "
                          "{\"polygon\": ..., \"radius\": r}");
  }
  reader.Finish();
  return shape;
}

Json EncodeRing(const geometry::Ring& ring) {
  Json out = Json::array();
  for (const geometry::Point2& p : ring) out.push_back({p.x, p.y});
  return out;
}

Json EncodeCurvePiece(const geometry::CurvePiece& p) {
  using Kind = geometry::CurvePiece::Kind;
  if (p.kind == Kind::kLine) return {{"line", {{p.a.x, p.a.y}, {p.b.x, p.b.y}}}};
  if (p.kind == Kind::kArc) {
    // A whole circle is equal angles; else the end, which the decoder turns
    // back into the sweep (to its rounding).
    const bool whole = std::fabs(p.sweep) >= 2 * std::numbers::pi;
    return {{"arc",
             {{"center", {p.center.x, p.center.y}},
              {"radius", p.radius},
              {"start", whole ? 0.0 : p.start},
              {"end", whole ? 0.0 : p.start + p.sweep},
              {"ccw", p.sweep > 0}}}};
  }
  Json spline = {{"degree", p.spline.degree},
                 {"knots", p.spline.knots},
                 {"points", EncodeRing(p.spline.points)}};
  if (!p.spline.weights.empty()) spline["weights"] = p.spline.weights;
  return {{"bspline", std::move(spline)}};
}

namespace {

Json EncodeCurvedRing(const geometry::CurvedRing& ring) {
  Json out = Json::array();
  for (const geometry::CurvePiece& p : ring) out.push_back(EncodeCurvePiece(p));
  return out;
}

// {"outer": ring, "holes": [ring, ...]} of either kind of polygon.
template <class Polygon, class EncodeOne>
Json EncodeRings(const Polygon& polygon, EncodeOne encode_ring) {
  Json holes = Json::array();
  for (const auto& h : polygon.holes) holes.push_back(encode_ring(h));
  return {{"outer", encode_ring(polygon.outer)}, {"holes", std::move(holes)}};
}

}  // namespace

Json EncodePolygon(const geometry::PolygonWithHoles& polygon) {
  return EncodeRings(polygon, EncodeRing);
}

Json EncodeCurvedPolygon(const geometry::CurvedPolygon2& polygon) {
  return EncodeRings(polygon, EncodeCurvedRing);
}

Json EncodePolygonSet(const geometry::PolygonSet& set) {
  Json out = Json::array();
  for (const geometry::PolygonWithHoles& p : set) out.push_back(EncodePolygon(p));
  return out;
}

std::size_t CountVertices(const geometry::PolygonWithHoles& polygon) {
  std::size_t n = polygon.outer.size();
  for (const geometry::Ring& h : polygon.holes) n += h.size();
  return n;
}

std::size_t CountVertices(const geometry::RoundedShape2& shape) {
  switch (shape.core) {
    case geometry::RoundedShape2::Core::kPoint:
      return 1;
    case geometry::RoundedShape2::Core::kSegment:
      return 2;
    case geometry::RoundedShape2::Core::kPolygon:
      break;
    case geometry::RoundedShape2::Core::kCurved:
      return geometry::CurvedControlPoints(shape.curved_core);
  }
  return CountVertices(shape.polygon);
}

Problem GeometryProblem(const geometry::Error& error,
                        const std::vector<std::string>& input_pointers) {
  std::vector<FieldError> errors;
  std::string first_polygon;
  for (const geometry::Location& at : error.locations) {
    const std::string& polygon = at.input >= 0 && at.input < static_cast<int>(input_pointers.size())
                                     ? input_pointers[at.input]
                                     : std::string();
    if (first_polygon.empty()) first_polygon = polygon;
    errors.push_back({LocationPointer(at, polygon), error.message});
  }
  std::string detail = first_polygon;
  if (!detail.empty()) detail.append(": ");
  detail.append(error.message);
  return Problem(422, "invalid-geometry", "Invalid geometry", std::move(detail), std::move(errors),
                 geometry::StatusName(error.status));
}

}  // namespace cspace::server
