#pragma once
// JSON <-> geometry types, strict: wrong types, missing fields and unknown
// fields throw a 422 Problem whose JSON Pointer names the offending value.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cspace/geometry/result.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/server/problem.h"

namespace cspace::server {

using Json = nlohmann::json;

// Reads the members of one JSON object; Finish() rejects members nobody read.
class ObjectReader {
 public:
  ObjectReader(const Json& object, std::string pointer);
  const Json* Optional(const char* key);
  const Json& Required(const char* key);
  std::string PointerTo(const char* key) const { return pointer_ + "/" + key; }
  void Finish() const;

 private:
  const Json& object_;
  std::string pointer_;
  std::vector<std::string> read_;
};

double DecodeNumber(const Json& j, const std::string& pointer);
bool DecodeBool(const Json& j, const std::string& pointer);
geometry::Point2 DecodePoint2(const Json& j, const std::string& pointer);
// The points of a list, parsed or as ParseDocument packed it; element i's
// errors name pointer/i. Precondition: the list is an array or packed.
std::vector<geometry::Point2> DecodePoints2(const Json& list, const std::string& pointer);

// {"outer": [[x,y],...], "holes": [[[x,y],...],...]}. Throws a 422 "limit"
// problem when the rings hold more than max_vertices vertices in all.
geometry::PolygonWithHoles DecodePolygon(const Json& j, const std::string& pointer,
                                         std::size_t max_vertices);

// A 2D shape (proto: common.schema.json#/$defs/Shape): a polygon as above,
// or {"disk": r, "center": [x, y]} (center default [0, 0]),
// {"capsule": [a, b], "radius": r}, {"polygon": polygon, "radius": r}.
// Radii are finite and at most 1e60, above 0 (a rounded polygon's may be 0).
// core_pointer receives the pointer that geometry errors on the shape are
// relative to (pointer/polygon for a rounded polygon). Vertex limit as
// DecodePolygon's.
geometry::RoundedShape2 DecodeShape2(const Json& j, const std::string& pointer,
                                     std::size_t max_vertices, std::string* core_pointer);

Json EncodeRing(const geometry::Ring& ring);
Json EncodePolygon(const geometry::PolygonWithHoles& polygon);
Json EncodePolygonSet(const geometry::PolygonSet& set);
// A region bounded by rings of pieces, in the form DecodeShape2 reads
// (proto: CurvedPolygon): {"line": [a, b]}, {"arc": {"center", "radius",
// "start", "end", "ccw"}} (a whole circle from 0 to 0), {"bspline": {...}}.
Json EncodeCurvedPolygon(const geometry::CurvedPolygon2& polygon);
// One piece of such a ring.
Json EncodeCurvePiece(const geometry::CurvePiece& piece);

// Vertices of all rings.
std::size_t CountVertices(const geometry::PolygonWithHoles& polygon);
// Vertices of a shape's core: its polygon's, or 1 or 2 for a point or segment.
std::size_t CountVertices(const geometry::RoundedShape2& shape);

// A 422 "invalid-geometry" problem for a geometry error. input_pointers[i] is
// the JSON Pointer of the polygon that Location::input == i refers to.
Problem GeometryProblem(const geometry::Error& error,
                        const std::vector<std::string>& input_pointers);

}  // namespace cspace::server
