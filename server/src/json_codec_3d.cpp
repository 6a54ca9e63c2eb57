#include "cspace/server/json_codec_3d.h"

#include <cmath>
#include <cstdio>

#include "cspace/geometry/polytope_3d.h"
#include "json_document.h"

namespace cspace::server {
namespace {

const char* TypeName(const Json& j) { return j.is_number() ? "number" : j.type_name(); }

int DecodeIndex(const Json& j, const std::string& pointer) {
  const double v = DecodeNumber(j, pointer);
  if (v != std::floor(v) || v < 0 || v > 2147483647.0) {
    throw SchemaViolation(pointer, "expected a vertex index (a non-negative integer)");
  }
  return static_cast<int>(v);
}

Body3Input::Part DecodePolytope3(const Json& j, const std::string& pointer,
                                 std::size_t max_vertices) {
  ObjectReader reader(j, pointer);
  Body3Input::Part part;
  part.pointer = pointer;
  const Json& vertices = reader.Required("vertices");
  const std::string vp = pointer + "/vertices";
  if (!IsList(vertices)) {
    throw SchemaViolation(vp,
                          std::string("expected an array of points, got ") + TypeName(vertices));
  }
  const std::size_t n = ListSize(vertices);
  if (n < 4) {
    throw SchemaViolation(vp, "a polytope needs at least 4 vertices, got " + std::to_string(n));
  }
  if (n > max_vertices) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "polytope has " + std::to_string(n) + " vertices; the limit is " +
                      std::to_string(max_vertices),
                  {{vp, "too many vertices"}}, "too_many_vertices");
  }
  part.polytope.vertices = DecodePoints3(vertices, vp);
  if (const Json* faces = reader.Optional("faces")) {
    const std::string fp = pointer + "/faces";
    if (!faces->is_array()) {
      throw SchemaViolation(fp, std::string("expected an array of faces, got ") + TypeName(*faces));
    }
    part.faces_given = true;
    for (std::size_t f = 0; f < faces->size(); ++f) {
      const Json& face = (*faces)[f];
      const std::string p = fp + "/" + std::to_string(f);
      if (!face.is_array() || face.size() < 3) {
        throw SchemaViolation(p, "a face is an array of at least 3 vertex indices");
      }
      std::vector<int>& out = part.polytope.faces.emplace_back();
      for (std::size_t k = 0; k < face.size(); ++k) {
        out.push_back(DecodeIndex(face[k], p + "/" + std::to_string(k)));
      }
    }
  }
  reader.Finish();
  return part;
}

}  // namespace

std::vector<geometry::Point3> DecodePoints3(const Json& list, const std::string& pointer) {
  std::vector<geometry::Point3> out;
  out.reserve(ListSize(list));
  const bool packed = IsPackedPoints(list);
  for (std::size_t i = 0; i < ListSize(list); ++i) {
    if (packed && PackedPointDimension(list) == 3) {
      out.push_back({PackedCoordinate(list, i, 0), PackedCoordinate(list, i, 1),
                     PackedCoordinate(list, i, 2)});
    } else {
      out.push_back(
          DecodePoint3(packed ? PackedPoint(list, i) : list[i], pointer + "/" + std::to_string(i)));
    }
  }
  return out;
}

geometry::Point3 DecodePoint3(const Json& j, const std::string& pointer) {
  if (!j.is_array() || j.size() != 3) throw SchemaViolation(pointer, "expected a point [x, y, z]");
  return {DecodeNumber(j[0], pointer + "/0"), DecodeNumber(j[1], pointer + "/1"),
          DecodeNumber(j[2], pointer + "/2")};
}

Body3Input DecodeBody3(const Json& j, const std::string& pointer, std::size_t max_vertices) {
  Body3Input body;
  if (j.is_object() && j.contains("parts")) {
    ObjectReader reader(j, pointer);
    const Json& parts = reader.Required("parts");
    reader.Finish();
    const std::string pp = pointer + "/parts";
    if (!parts.is_array() || parts.empty()) {
      throw SchemaViolation(pp, "expected a non-empty array of convex polytopes");
    }
    body.as_parts = true;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      body.parts.push_back(DecodePolytope3(parts[i], pp + "/" + std::to_string(i), max_vertices));
    }
  } else {
    body.parts.push_back(DecodePolytope3(j, pointer, max_vertices));
  }
  return body;
}

std::vector<geometry::Polytope3> ValidBody3OrThrow(const Body3Input& body) {
  std::vector<geometry::Polytope3> out;
  for (const Body3Input::Part& part : body.parts) {
    auto valid = part.faces_given ? geometry::ValidateConvexPolytope(part.polytope)
                                  : geometry::ConvexHull3(part.polytope.vertices);
    if (!valid.ok()) throw Polytope3Problem(valid.error(), part.pointer);
    out.push_back(std::move(valid).value());
  }
  return out;
}

Json EncodePolytope3(const geometry::Polytope3& polytope, double volume) {
  Json vertices = Json::array();
  for (const geometry::Point3& p : polytope.vertices) vertices.push_back({p.x, p.y, p.z});
  return {{"vertices", std::move(vertices)}, {"faces", polytope.faces}, {"volume", volume}};
}

std::string EncodeObj(const std::vector<geometry::Polytope3>& polytopes,
                      const std::string& comment) {
  std::string out = "# ";
  out += comment;
  out += '\n';
  std::size_t base = 1;
  char line[128];
  for (std::size_t i = 0; i < polytopes.size(); ++i) {
    const geometry::Polytope3& p = polytopes[i];
    out += "o part_";
    out += std::to_string(i);
    out += '\n';
    for (const geometry::Point3& v : p.vertices) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x, v.y, v.z);
      out += line;
    }
    for (const auto& f : p.faces) {
      out += "f";
      for (const auto k : f) {
        out += ' ';
        out += std::to_string(base + static_cast<std::size_t>(k));
      }
      out += "\n";
    }
    base += p.vertices.size();
  }
  return out;
}

std::string EncodeObj(const geometry::TriangleMesh& mesh, const std::string& comment) {
  std::string out = "# " + comment + "\no boundary\n";
  out.reserve(out.size() + mesh.vertices.size() * 48 + mesh.triangles.size() * 24);
  char line[128];
  for (const geometry::Point3& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x, v.y, v.z);
    out += line;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    out += line;
  }
  return out;
}

Problem Polytope3Problem(const geometry::Error& error, const std::string& pointer) {
  std::vector<FieldError> errors;
  for (const geometry::Location& at : error.locations) {
    std::string p = pointer;
    if (at.ring >= 0) {
      p += "/faces/" + std::to_string(at.ring);
    } else if (at.vertex >= 0) {
      p += "/vertices/" + std::to_string(at.vertex);
    }
    errors.push_back({p, error.message});
  }
  if (errors.empty()) errors.push_back({pointer, error.message});
  return Problem(422, "invalid-geometry", "Invalid geometry", pointer + ": " + error.message,
                 std::move(errors), geometry::StatusName(error.status));
}

}  // namespace cspace::server
