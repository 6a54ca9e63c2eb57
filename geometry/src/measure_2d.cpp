#include "cspace/geometry/measure_2d.h"

#include <algorithm>
#include <cmath>

namespace cspace::geometry {

double SignedArea(const Ring& ring) {
  if (ring.size() < 3) return 0.0;
  const long double x0 = ring[0].x, y0 = ring[0].y;
  long double twice = 0.0L;
  for (size_t i = 1; i + 1 < ring.size(); ++i) {
    const long double ax = ring[i].x - x0, ay = ring[i].y - y0;
    const long double bx = ring[i + 1].x - x0, by = ring[i + 1].y - y0;
    twice += ax * by - ay * bx;
  }
  return static_cast<double>(twice / 2.0L);
}

double Perimeter(const Ring& ring) {
  double p = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    p += std::hypot(b.x - a.x, b.y - a.y);
  }
  return p;
}

double Area(const PolygonWithHoles& polygon) {
  double area = std::fabs(SignedArea(polygon.outer));
  for (const Ring& hole : polygon.holes) area -= std::fabs(SignedArea(hole));
  return area;
}

double Area(const PolygonSet& set) {
  double area = 0.0;
  for (const PolygonWithHoles& p : set) area += Area(p);
  return area;
}

Box2 BoundingBox(const Ring& ring) {
  if (ring.empty()) return Box2{};
  Box2 b{ring[0].x, ring[0].y, ring[0].x, ring[0].y};
  for (const Point2& p : ring) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

}  // namespace cspace::geometry
