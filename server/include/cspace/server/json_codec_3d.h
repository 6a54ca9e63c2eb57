#pragma once
// JSON <-> 3D bodies, strict like json_codec.h.
//
// Polytope: {"vertices": [[x,y,z],...]} (its convex hull is taken) or
// {"vertices": [...], "faces": [[i,j,k,...],...]} (a boundary to validate).
// Body: a Polytope, or {"parts": [Polytope,...]} (a non-convex body as convex parts).

#include <string>
#include <vector>

#include "cspace/geometry/grid_mesh.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"
#include "cspace/server/json_codec.h"

namespace cspace::server {

geometry::Point3 DecodePoint3(const Json& j, const std::string& pointer);
// The points of a list, parsed or packed (DecodePoints2's 3D twin).
std::vector<geometry::Point3> DecodePoints3(const Json& list, const std::string& pointer);

struct Body3Input {
  struct Part {
    geometry::Polytope3 polytope;
    bool faces_given = false;
    std::string pointer;  // JSON Pointer of this polytope in the request
  };
  std::vector<Part> parts;
  bool as_parts = false;  // given as {"parts": [...]}
};

// Throws 422 problems naming the offending member; vertices counts all parts'
// vertices against max_vertices_per_polytope (per part).
Body3Input DecodeBody3(const Json& j, const std::string& pointer, std::size_t max_vertices);

// The parts in normal form (ConvexHull3 or ValidateConvexPolytope); throws a
// 422 invalid-geometry problem naming /faces/F or /vertices/V of the part.
std::vector<geometry::Polytope3> ValidBody3OrThrow(const Body3Input& body);

// {"vertices": [[x,y,z],...], "faces": [[...],...], "volume": v}
Json EncodePolytope3(const geometry::Polytope3& polytope, double volume);

// Wavefront OBJ of polytopes (one "o" object each, 1-based indices).
std::string EncodeObj(const std::vector<geometry::Polytope3>& polytopes,
                      const std::string& comment);
// A triangle mesh as Wavefront OBJ (one object, "o boundary").
std::string EncodeObj(const geometry::TriangleMesh& mesh, const std::string& comment);

// A 422 invalid-geometry problem for a 3D error of the polytope at pointer.
Problem Polytope3Problem(const geometry::Error& error, const std::string& pointer);

}  // namespace cspace::server
