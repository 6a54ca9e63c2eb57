#include "cgal_oracle_3d.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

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
  out.volume = CGAL::to_double(CGAL::Polygon_mesh_processing::volume(mesh));
  return out;
}

}  // namespace

HullOfSums CgalHullOfSums(const std::vector<geometry::Point3>& a,
                          const std::vector<geometry::Point3>& b, bool exact) {
  if (exact) return Hull<CGAL::Exact_predicates_exact_constructions_kernel>(a, b);
  return Hull<CGAL::Exact_predicates_inexact_constructions_kernel>(a, b);
}

}  // namespace cspace::testing
