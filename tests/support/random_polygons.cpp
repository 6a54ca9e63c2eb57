#include "random_polygons.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cspace/geometry/predicates_2d.h"

namespace cspace::testing {

using geometry::Point2;

geometry::Ring ConvexHull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end(), geometry::LexLess);
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  geometry::Ring hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && geometry::Orientation(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && geometry::Orientation(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

geometry::PolygonWithHoles RandomConvexPolygon(std::mt19937_64& rng, int n, double rx, double ry,
                                               Point2 center) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  const double rot = angle(rng);
  const double c = std::cos(rot), s = std::sin(rot);
  std::vector<Point2> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = angle(rng);
    const double x = rx * std::cos(t), y = ry * std::sin(t);
    pts.push_back({center.x + c * x - s * y, center.y + s * x + c * y});
  }
  return {ConvexHull(std::move(pts)), {}};
}

geometry::PolygonWithHoles RegularPolygon(int n, double r, Point2 center, double phase) {
  geometry::PolygonWithHoles p;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2.0 * std::numbers::pi * i / n;
    p.outer.push_back({center.x + r * std::cos(t), center.y + r * std::sin(t)});
  }
  return p;
}

geometry::PolygonWithHoles Rectangle(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

}  // namespace cspace::testing
