#include "cgal_oracle_3d.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/intersections.h>

#include <chrono>
#include <numeric>

namespace cspace::testing {
namespace {

// The hull of points as the library computed it before its own quickhull:
// CGAL's convex_hull_3 (Epick) into a Surface_mesh, exactly coplanar
// triangles merged, vertices exactly on a hull edge dropped.
using HullKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = HullKernel::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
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
geometry::Polytope3 DropStraightCorners(const Mesh& mesh, std::vector<std::vector<int>> faces) {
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
  geometry::Polytope3 out;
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

template <class K>
HullOfSums Hull(const std::vector<geometry::Point3>& a, const std::vector<geometry::Point3>& b) {
  using P = typename K::Point_3;
  using V = typename K::Vector_3;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<P> sums;
  sums.reserve(a.size() * b.size());
  for (const auto& p : a) {
    const P pa(p.x, p.y, p.z);
    for (const auto& q : b) sums.push_back(pa + V(q.x, q.y, q.z));
  }
  CGAL::Surface_mesh<P> mesh;
  CGAL::convex_hull_3(sums.begin(), sums.end(), mesh);
  HullOfSums out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto v : mesh.vertices()) {
    const P& p = mesh.point(v);
    out.vertices.push_back(
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  // Relative to one hull vertex: about the origin the sum cancels badly for
  // small bodies far from it.
  using FT = typename K::FT;
  const P o = mesh.point(*mesh.vertices().begin());
  FT six_volume = 0;
  for (const auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const P& p = mesh.point(mesh.source(h));
    const P& q = mesh.point(mesh.target(h));
    const P& r = mesh.point(mesh.target(mesh.next(h)));
    six_volume += CGAL::determinant(p - o, q - o, r - o);
  }
  out.volume = CGAL::to_double(six_volume / 6);
  return out;
}

}  // namespace

HullOfSums CgalHullOfSums(const std::vector<geometry::Point3>& a,
                          const std::vector<geometry::Point3>& b, bool exact) {
  if (exact) return Hull<CGAL::Exact_predicates_exact_constructions_kernel>(a, b);
  return Hull<CGAL::Exact_predicates_inexact_constructions_kernel>(a, b);
}

}  // namespace cspace::testing

namespace cspace::testing {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_3 P(const geometry::Point3& p) { return {p.x, p.y, p.z}; }

bool InsidePolytope(const geometry::Polytope3& p, const geometry::Point3& x) {
  for (const auto& f : p.faces) {
    if (CGAL::orientation(P(p.vertices[f[0]]), P(p.vertices[f[1]]), P(p.vertices[f[2]]), P(x)) ==
        CGAL::POSITIVE) {
      return false;
    }
  }
  return true;
}

template <class Shape>
bool AnyTriangleMeets(const geometry::Polytope3& p, const Shape& shape) {
  for (const auto& f : p.faces) {
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
      const K::Triangle_3 t(P(p.vertices[f[0]]), P(p.vertices[f[i]]), P(p.vertices[f[i + 1]]));
      if (CGAL::do_intersect(t, shape)) return true;
    }
  }
  return false;
}

}  // namespace

bool CgalPolytopeMeetsBox(const geometry::Polytope3& p, const geometry::Point3& lo,
                          const geometry::Point3& hi) {
  return AnyTriangleMeets(p, K::Iso_cuboid_3(P(lo), P(hi))) || InsidePolytope(p, lo);
}

bool CgalPolytopeMeetsSegment(const geometry::Polytope3& p, const geometry::Point3& a,
                              const geometry::Point3& b) {
  // A degenerate Segment_3 is outside do_intersect's contract: a point is tested alone.
  if (a == b) return InsidePolytope(p, a);
  return AnyTriangleMeets(p, K::Segment_3(P(a), P(b))) || InsidePolytope(p, a);
}

bool CgalSegmentMeetsBox(const geometry::Point3& a, const geometry::Point3& b,
                         const geometry::Box3& box) {
  using E = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto at = [](const geometry::Point3& p) { return E::Point_3(p.x, p.y, p.z); };
  const E::Iso_cuboid_3 cuboid(at(box.lo), at(box.hi));
  if (a == b) return !cuboid.has_on_unbounded_side(at(a));
  return CGAL::do_intersect(E::Segment_3(at(a), at(b)), cuboid);
}

geometry::Polytope3 CgalConvexHull3(const std::vector<geometry::Point3>& points) {
  std::vector<P3> cgal_points;
  for (const geometry::Point3& p : points) cgal_points.emplace_back(p.x, p.y, p.z);
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);
  return DropStraightCorners(mesh, MergeCoplanar(mesh));
}

}  // namespace cspace::testing
