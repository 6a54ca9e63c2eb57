#include "cgal_oracle_3d.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/intersections.h>

#include <chrono>

namespace cspace::testing {
namespace {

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

}  // namespace cspace::testing
