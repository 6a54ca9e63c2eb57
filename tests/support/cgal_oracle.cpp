#include "cgal_oracle.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <chrono>

namespace cspace::testing {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonHoles = CGAL::Polygon_with_holes_2<Kernel>;

Polygon ToCgal(const geometry::Ring& ring) {
  Polygon p;
  for (const geometry::Point2& v : ring) p.push_back(Point(v.x, v.y));
  return p;
}

PolygonHoles ToCgal(const geometry::PolygonWithHoles& poly) {
  PolygonHoles out(ToCgal(poly.outer));
  for (const geometry::Ring& h : poly.holes) out.add_hole(ToCgal(h));
  return out;
}

std::size_t NonCollinearVertices(const Polygon& p) {
  const std::size_t n = p.size();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!CGAL::collinear(p[(i + n - 1) % n], p[i], p[(i + 1) % n])) ++count;
  }
  return count;
}

}  // namespace

OracleSum CgalMinkowskiSum(const geometry::PolygonWithHoles& a, const geometry::PolygonWithHoles& b,
                           double* sum_seconds) {
  const PolygonHoles ca = ToCgal(a), cb = ToCgal(b);
  const auto start = std::chrono::steady_clock::now();
  const PolygonHoles sum = a.holes.empty() && b.holes.empty()
                               ? CGAL::minkowski_sum_2(ca.outer_boundary(), cb.outer_boundary())
                               : CGAL::minkowski_sum_2(ca, cb);
  if (sum_seconds != nullptr) {
    *sum_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  OracleSum out;
  out.components = 1;
  Kernel::FT area = sum.outer_boundary().area();
  out.outer_vertices = NonCollinearVertices(sum.outer_boundary());
  out.vertices = out.outer_vertices;
  for (auto h = sum.holes_begin(); h != sum.holes_end(); ++h) {
    area -= CGAL::abs(h->area());
    out.vertices += NonCollinearVertices(*h);
    ++out.holes;
  }
  out.area = CGAL::to_double(area);
  return out;
}

}  // namespace cspace::testing
