#include "cgal_offset_oracle.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/approximated_offset_2.h>

#include <chrono>
#include <cmath>

namespace cspace::testing {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using OffsetPolygon = Traits::Polygon_2;

// Twice the signed area of a boundary of lines and arcs: each piece's
// shoelace term, and for an arc the circular segment between it and its
// chord (added for a counter-clockwise arc, taken away for a clockwise one).
double TwiceArea(const OffsetPolygon& p) {
  double twice = 0;
  for (auto it = p.curves_begin(); it != p.curves_end(); ++it) {
    const double x0 = CGAL::to_double(it->source().x()), y0 = CGAL::to_double(it->source().y());
    const double x1 = CGAL::to_double(it->target().x()), y1 = CGAL::to_double(it->target().y());
    twice += x0 * y1 - x1 * y0;
    if (it->is_linear()) continue;
    const double r2 = CGAL::to_double(it->supporting_circle().squared_radius());
    // The angle the arc sweeps, from the chord's length: x-monotone arcs
    // are at most half circles.
    const double chord = std::hypot(x1 - x0, y1 - y0);
    const double theta = 2 * std::asin(std::min(1.0, chord / (2 * std::sqrt(r2))));
    const double segment = r2 * (theta - std::sin(theta));
    twice += it->orientation() == CGAL::COUNTERCLOCKWISE ? segment : -segment;
  }
  return twice;
}

}  // namespace

OracleOffset CgalApproximatedOffset(const geometry::PolygonWithHoles& polygon, double radius,
                                    double eps) {
  CGAL::Polygon_2<Kernel> p;
  for (const geometry::Point2& v : polygon.outer) p.push_back(Kernel::Point_2(v.x, v.y));
  OracleOffset out;
  const auto t0 = std::chrono::steady_clock::now();
  const auto offset = CGAL::approximated_offset_2(p, radius, eps);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double twice = TwiceArea(offset.outer_boundary());
  out.curves = offset.outer_boundary().size();
  for (auto h = offset.holes_begin(); h != offset.holes_end(); ++h) {
    twice += TwiceArea(*h);  // clockwise: negative
    out.curves += h->size();
  }
  out.area = twice / 2;
  return out;
}

}  // namespace cspace::testing
