#include "cspace/geometry/polytope_3d.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "coordinates_3d.h"

namespace cspace::geometry {

double Volume(const Polytope3& polytope) {
  if (polytope.vertices.empty()) return 0.0;
  // Relative to one vertex, to keep the cancellation of large coordinates small.
  const Point3 o = polytope.vertices.front();
  double six_volume = 0.0;
  for (const auto& face : polytope.faces) {
    const Point3& p0 = polytope.vertices[face[0]];
    const double ax = p0.x - o.x, ay = p0.y - o.y, az = p0.z - o.z;
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      const Point3& p1 = polytope.vertices[face[i]];
      const Point3& p2 = polytope.vertices[face[i + 1]];
      const double bx = p1.x - o.x, by = p1.y - o.y, bz = p1.z - o.z;
      const double cx = p2.x - o.x, cy = p2.y - o.y, cz = p2.z - o.z;
      six_volume += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    }
  }
  return six_volume / 6.0;
}

Polytope3 ReflectAboutReference3(const Polytope3& polytope, Point3 reference) {
  Polytope3 r;
  r.vertices.reserve(polytope.vertices.size());
  for (const Point3& v : polytope.vertices) {
    r.vertices.push_back({reference.x - v.x, reference.y - v.y, reference.z - v.z});
  }
  r.faces = polytope.faces;
  for (auto& face : r.faces) std::reverse(face.begin(), face.end());
  return r;
}

}  // namespace cspace::geometry

namespace cspace::geometry::detail {

std::optional<Error> CheckCoordinates3(std::span<const Point3> points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point3& p = points[i];
    const Location where{0, -1, static_cast<int>(i)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return Error{Status::kNonFiniteCoordinate,
                   "vertex " + std::to_string(i) + " has a non-finite coordinate",
                   {where}};
    }
    if (std::fabs(p.x) > kMaxCoordinate3 || std::fabs(p.y) > kMaxCoordinate3 ||
        std::fabs(p.z) > kMaxCoordinate3) {
      return Error{Status::kCoordinateTooLarge,
                   "vertex " + std::to_string(i) + " has a coordinate above 1e40 in magnitude",
                   {where}};
    }
  }
  return std::nullopt;
}

}  // namespace cspace::geometry::detail
