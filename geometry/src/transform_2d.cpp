#include "cspace/geometry/transform_2d.h"

namespace cspace::geometry {
namespace {

template <class F>
PolygonWithHoles MapPoints(const PolygonWithHoles& polygon, F f) {
  PolygonWithHoles out;
  out.outer.reserve(polygon.outer.size());
  for (const Point2& p : polygon.outer) out.outer.push_back(f(p));
  out.holes.reserve(polygon.holes.size());
  for (const Ring& hole : polygon.holes) {
    Ring& mapped = out.holes.emplace_back();
    mapped.reserve(hole.size());
    for (const Point2& p : hole) mapped.push_back(f(p));
  }
  return out;
}

}  // namespace

PolygonWithHoles Translate(const PolygonWithHoles& polygon, Vector2 t) {
  return MapPoints(polygon, [t](const Point2& p) { return p + t; });
}

PolygonWithHoles ReflectAboutReference(const PolygonWithHoles& robot, Point2 reference) {
  return MapPoints(robot, [reference](const Point2& p) {
    return Point2{reference.x - p.x, reference.y - p.y};
  });
}

}  // namespace cspace::geometry
