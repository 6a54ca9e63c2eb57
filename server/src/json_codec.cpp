#include "cspace/server/json_codec.h"

#include <algorithm>
#include <cmath>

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

geometry::PolygonWithHoles DecodePolygon(const Json& j, const std::string& pointer,
                                         std::size_t max_vertices) {
  ObjectReader reader(j, pointer);
  std::size_t budget = max_vertices;
  geometry::PolygonWithHoles polygon;
  polygon.outer = DecodeRing(reader.Required("outer"), reader.PointerTo("outer"), budget);
  if (const Json* holes = reader.Optional("holes")) {
    const std::string hp = reader.PointerTo("holes");
    if (!holes->is_array()) {
      throw SchemaViolation(hp, std::string("expected an array of rings, got ") + TypeName(*holes));
    }
    for (std::size_t h = 0; h < holes->size(); ++h) {
      polygon.holes.push_back(DecodeRing((*holes)[h], hp + "/" + std::to_string(h), budget));
    }
  }
  reader.Finish();
  return polygon;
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

geometry::RoundedShape2 DecodeShape2(const Json& j, const std::string& pointer,
                                     std::size_t max_vertices, std::string* core_pointer) {
  *core_pointer = pointer;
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
    shape = geometry::MakeRoundedPolygon(
        DecodePolygon(*polygon, *core_pointer, max_vertices),
        DecodeRadius(reader.Required("radius"), reader.PointerTo("radius"), true));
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

Json EncodePolygon(const geometry::PolygonWithHoles& polygon) {
  Json holes = Json::array();
  for (const geometry::Ring& h : polygon.holes) holes.push_back(EncodeRing(h));
  return {{"outer", EncodeRing(polygon.outer)}, {"holes", std::move(holes)}};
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
