#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string>
#include <unordered_map>

#include "coordinates_3d.h"
#include "cspace/geometry/polytope_3d.h"

namespace cspace::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;

std::uint64_t Key(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

Error FaceError(Status status, int face, int vertex, const std::string& message) {
  return Error{status, "face " + std::to_string(face) + ": " + message, {{0, face, vertex}}};
}

std::string EdgeName(int u, int v) {
  return "edge (" + std::to_string(u) + ", " + std::to_string(v) + ")";
}

class PolytopeChecker {
 public:
  explicit PolytopeChecker(const Polytope3& p) : p_(p) {
    for (const Point3& v : p.vertices) pts_.emplace_back(v.x, v.y, v.z);
  }
  std::optional<Error> Check();

 private:
  std::optional<Error> CheckIndices();
  std::optional<Error> CheckClosed();
  std::optional<Error> CheckPlanar();
  std::optional<Error> CheckConvex();

  const Polytope3& p_;
  std::vector<P3> pts_;
  std::unordered_map<std::uint64_t, int> directed_;  // (u, v) -> face listing u -> v
  std::vector<std::array<int, 3>> plane_;            // per face: three non-collinear corners
};

std::optional<Error> PolytopeChecker::CheckIndices() {
  const int n = static_cast<int>(p_.vertices.size());
  if (p_.faces.size() < 4) {
    return Error{Status::kTooFewVertices, "a polytope needs at least 4 faces", {}};
  }
  for (int f = 0; f < static_cast<int>(p_.faces.size()); ++f) {
    const auto& face = p_.faces[f];
    if (face.size() < 3) return FaceError(Status::kTooFewVertices, f, -1, "fewer than 3 vertices");
    for (std::size_t i = 0; i < face.size(); ++i) {
      if (face[i] < 0 || face[i] >= n) {
        return FaceError(Status::kTooFewVertices, f, -1,
                         "vertex index " + std::to_string(face[i]) + " out of range");
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (face[j] == face[i]) {
          return FaceError(Status::kTooFewVertices, f, face[i],
                           "vertex " + std::to_string(face[i]) + " repeated");
        }
      }
    }
  }
  return std::nullopt;
}

// Every directed edge once, with its reverse in another face; one connected
// surface with V - E + F = 2 (a sphere); every vertex used.
std::optional<Error> PolytopeChecker::CheckClosed() {
  const int nf = static_cast<int>(p_.faces.size());
  std::size_t half_edges = 0;
  for (int f = 0; f < nf; ++f) {
    const auto& face = p_.faces[f];
    for (std::size_t i = 0; i < face.size(); ++i) {
      const int u = face[i], v = face[(i + 1) % face.size()];
      const auto [it, fresh] = directed_.emplace(Key(u, v), f);
      if (!fresh) {
        return FaceError(Status::kWrongOrientation, f, u,
                         EdgeName(u, v) + " is also listed in this direction by face " +
                             std::to_string(it->second) +
                             ": one of them is clockwise seen from outside");
      }
      ++half_edges;
    }
  }
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(p_.vertices.size(), 0);
  for (const auto& [key, f] : directed_) {
    const int u = static_cast<int>(key >> 32), v = static_cast<int>(key & 0xffffffffu);
    used[u] = 1;
    const auto it = directed_.find(Key(v, u));
    if (it == directed_.end()) {
      return FaceError(Status::kNotClosed, f, u,
                       EdgeName(u, v) + " has no face on its other side: the surface is open");
    }
    parent[find(f)] = find(it->second);
  }
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) {
      return Error{Status::kNotClosed,
                   "vertex " + std::to_string(v) + " belongs to no face",
                   {{0, -1, static_cast<int>(v)}}};
    }
  }
  for (int f = 0; f < nf; ++f) {
    if (find(f) != find(0)) {
      return FaceError(Status::kNotClosed, f, -1, "not connected to face 0: more than one body");
    }
  }
  const long euler = static_cast<long>(p_.vertices.size()) - static_cast<long>(half_edges / 2) +
                     static_cast<long>(nf);
  if (euler != 2) {
    return Error{Status::kNotClosed,
                 "V - E + F = " + std::to_string(euler) + ", not 2: the surface is not a sphere",
                 {}};
  }
  return std::nullopt;
}

// Each face exactly planar; records three non-collinear corners in the face's
// cyclic order as its oriented plane.
std::optional<Error> PolytopeChecker::CheckPlanar() {
  for (int f = 0; f < static_cast<int>(p_.faces.size()); ++f) {
    const auto& face = p_.faces[f];
    const int a = face[0];
    std::size_t i = 1;
    while (i < face.size() && pts_[face[i]] == pts_[a]) ++i;
    std::size_t j = i + 1;
    while (j < face.size() && CGAL::collinear(pts_[a], pts_[face[i]], pts_[face[j]])) ++j;
    if (j >= face.size()) {
      return FaceError(Status::kNonPlanarFace, f, -1, "degenerate: its vertices are collinear");
    }
    plane_.push_back({a, face[i], face[j]});
    for (int v : face) {
      if (!CGAL::coplanar(pts_[a], pts_[face[i]], pts_[face[j]], pts_[v])) {
        return FaceError(Status::kNonPlanarFace, f, v,
                         "vertex " + std::to_string(v) + " is not in the plane of the face");
      }
    }
  }
  return std::nullopt;
}

// Local convexity: at every edge the neighbouring face bends below the face's
// plane, and every face corner turns left. A closed, connected, locally
// convex surface that is a sphere is the boundary of a convex body.
std::optional<Error> PolytopeChecker::CheckConvex() {
  const int nf = static_cast<int>(p_.faces.size());
  std::optional<Error> reflex;
  bool any_convex = false;
  for (int f = 0; f < nf; ++f) {
    const auto& face = p_.faces[f];
    const auto [a, b, c] = plane_[f];
    int inner = -1;
    for (std::size_t i = 0; i < face.size(); ++i) {
      const int u = face[i], v = face[(i + 1) % face.size()];
      const int g = directed_.at(Key(v, u));
      for (int w : p_.faces[g]) {
        const CGAL::Orientation o = CGAL::orientation(pts_[a], pts_[b], pts_[c], pts_[w]);
        if (o == CGAL::COPLANAR) continue;
        if (o == CGAL::NEGATIVE) {
          any_convex = true;
          inner = w;
        } else if (!reflex) {
          reflex = FaceError(Status::kNotConvex, f, u,
                             EdgeName(u, v) + " with face " + std::to_string(g) +
                                 " is reflex (the body is not convex)");
        }
        break;
      }
    }
    if (inner < 0 || reflex) continue;
    for (std::size_t i = 0; i < face.size(); ++i) {
      const int u = face[(i + face.size() - 1) % face.size()], w = face[i];
      const int x = face[(i + 1) % face.size()];
      if (CGAL::orientation(pts_[u], pts_[w], pts_[x], pts_[inner]) == CGAL::POSITIVE) {
        return FaceError(
            Status::kNotConvex, f, w,
            "reflex corner at vertex " + std::to_string(w) + " (the face is not convex)");
      }
    }
  }
  if (reflex && !any_convex) {
    return FaceError(Status::kWrongOrientation, 0, -1,
                     "every face is clockwise seen from outside: the surface is inside out");
  }
  return reflex;
}

std::optional<Error> PolytopeChecker::Check() {
  if (auto e = CheckIndices()) return e;
  if (auto e = CheckClosed()) return e;
  if (auto e = CheckPlanar()) return e;
  return CheckConvex();
}

}  // namespace

Result<Polytope3> ValidateConvexPolytope(const Polytope3& polytope) {
  if (auto e = detail::CheckCoordinates3(polytope.vertices)) return *e;
  if (auto e = PolytopeChecker(polytope).Check()) return *e;
  return ConvexHull3(polytope.vertices);
}

}  // namespace cspace::geometry
