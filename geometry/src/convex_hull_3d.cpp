#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_map>

#include "coordinates_3d.h"
#include "cspace/geometry/polytope_3d.h"

namespace cspace::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;

P3 ToCgal(const Point3& p) { return {p.x, p.y, p.z}; }

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Indices of four points that span a tetrahedron, or an error: fewer than four
// distinct points, or all of them coplanar. Exact predicates.
Result<int> CheckSpan(std::span<const Point3> points) {
  const std::size_t n = points.size();
  std::size_t i1 = 1, i2 = 0, i3 = 0;
  while (i1 < n && points[i1] == points[0]) ++i1;
  // Fewer than 4 distinct points (looked for among the first few differing ones).
  std::vector<Point3> distinct;
  for (std::size_t i = 0; i < n && distinct.size() < 4; ++i) {
    if (std::find(distinct.begin(), distinct.end(), points[i]) == distinct.end()) {
      distinct.push_back(points[i]);
    }
  }
  if (distinct.size() < 4) {
    return Error{Status::kTooFewVertices, "a polytope needs at least 4 distinct points", {}};
  }
  for (i2 = i1 + 1; i2 < n; ++i2) {
    if (!CGAL::collinear(ToCgal(points[0]), ToCgal(points[i1]), ToCgal(points[i2]))) break;
  }
  if (i2 >= n) return Error{Status::kZeroVolume, "all points are collinear", {}};
  for (i3 = i2 + 1; i3 < n; ++i3) {
    if (!CGAL::coplanar(ToCgal(points[0]), ToCgal(points[i1]), ToCgal(points[i2]),
                        ToCgal(points[i3]))) {
      break;
    }
  }
  if (i3 >= n) return Error{Status::kZeroVolume, "all points are coplanar: the body is flat", {}};
  return 0;
}

// Merges exactly coplanar neighbouring triangles into one face: a union-find
// over faces, then each group's boundary cycle.
std::vector<std::vector<int>> MergeCoplanar(const Mesh& mesh) {
  const int nf = static_cast<int>(mesh.number_of_faces());
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    const auto t = mesh.opposite(h);
    const P3& p = mesh.point(mesh.source(h));
    const P3& q = mesh.point(mesh.target(h));
    const P3& r = mesh.point(mesh.target(mesh.next(h)));
    const P3& s = mesh.point(mesh.target(mesh.next(t)));
    if (CGAL::coplanar(p, q, r, s)) {
      parent[Find(parent, static_cast<int>(mesh.face(h)))] =
          Find(parent, static_cast<int>(mesh.face(t)));
    }
  }
  auto group = [&](Mesh::Halfedge_index h) { return Find(parent, static_cast<int>(mesh.face(h))); };
  std::vector<char> used(mesh.number_of_halfedges(), 0);
  std::vector<std::vector<int>> faces;
  for (const auto h0 : mesh.halfedges()) {
    if (used[h0] || group(h0) == group(mesh.opposite(h0))) continue;
    const int g = group(h0);
    std::vector<int>& cycle = faces.emplace_back();
    auto h = h0;
    do {
      used[h] = 1;
      cycle.push_back(static_cast<int>(mesh.target(h)));
      auto n = mesh.next(h);
      while (group(mesh.opposite(n)) == g) n = mesh.next(mesh.opposite(n));
      h = n;
    } while (h != h0);
  }
  return faces;
}

// Drops corners lying exactly on the segment between their neighbours (a
// point on a hull edge), then renumbers the vertices that remain.
Polytope3 DropStraightCorners(const Mesh& mesh, std::vector<std::vector<int>> faces) {
  const int nv = static_cast<int>(mesh.number_of_vertices());
  for (auto& f : faces) {
    bool changed = true;
    while (changed && f.size() > 3) {
      changed = false;
      for (std::size_t i = 0; i < f.size() && f.size() > 3; ++i) {
        const int u = f[(i + f.size() - 1) % f.size()], w = f[i], x = f[(i + 1) % f.size()];
        using VI = Mesh::Vertex_index;
        if (CGAL::collinear(mesh.point(VI(u)), mesh.point(VI(w)), mesh.point(VI(x)))) {
          f.erase(f.begin() + static_cast<long>(i));
          changed = true;
        }
      }
    }
  }
  std::vector<int> index(nv, -1);
  Polytope3 out;
  for (auto& f : faces) {
    for (int& v : f) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(out.vertices.size());
        const P3& p = mesh.point(Mesh::Vertex_index(v));
        out.vertices.push_back({p.x(), p.y(), p.z()});
      }
      v = index[v];
    }
  }
  out.faces = std::move(faces);
  return out;
}

// Faces in breadth-first order over shared edges from face 0, vertices in
// order of first use: neighbours on the surface (and so on the slope diagram)
// end up near each other in memory, which the overlay walks reward.
Polytope3 OrderForLocality(const Polytope3& p) {
  std::unordered_map<std::uint64_t, int> face_of_edge;
  auto key = [](int u, int v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
           static_cast<std::uint32_t>(v);
  };
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const auto& c = p.faces[f];
    for (std::size_t i = 0; i < c.size(); ++i)
      face_of_edge[key(c[i], c[(i + 1) % c.size()])] = int(f);
  }
  std::vector<char> seen(p.faces.size(), 0);
  std::vector<int> order{0};
  seen[0] = 1;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& c = p.faces[order[k]];
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int g = face_of_edge.at(key(c[(i + 1) % c.size()], c[i]));
      if (!seen[g]) {
        seen[g] = 1;
        order.push_back(g);
      }
    }
  }
  Polytope3 out;
  std::vector<int> index(p.vertices.size(), -1);
  for (int f : order) {
    std::vector<int>& face = out.faces.emplace_back();
    for (int v : p.faces[f]) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p.vertices[v]);
      }
      face.push_back(index[v]);
    }
  }
  return out;
}

}  // namespace

Result<Polytope3> ConvexHull3(std::span<const Point3> points) {
  if (auto e = detail::CheckCoordinates3(points)) return *e;
  if (Result<int> span = CheckSpan(points); !span.ok()) return span.error();
  std::vector<P3> cgal_points;
  cgal_points.reserve(points.size());
  for (const Point3& p : points) cgal_points.push_back(ToCgal(p));
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);
  return OrderForLocality(DropStraightCorners(mesh, MergeCoplanar(mesh)));
}

}  // namespace cspace::geometry
