#include "cspace/geometry/predicates_3d.h"

#include <CGAL/Mpzf.h>

namespace cspace::geometry::detail {

int DetOfDifferencesExact(const Point3& a0, const Point3& a1, const Point3& b0, const Point3& b1,
                          const Point3& c0, const Point3& c1) {
  using E = CGAL::Mpzf;
  const E ax = E(a1.x) - a0.x, ay = E(a1.y) - a0.y, az = E(a1.z) - a0.z;
  const E bx = E(b1.x) - b0.x, by = E(b1.y) - b0.y, bz = E(b1.z) - b0.z;
  const E cx = E(c1.x) - c0.x, cy = E(c1.y) - c0.y, cz = E(c1.z) - c0.z;
  return CGAL::sign(ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx));
}

}  // namespace cspace::geometry::detail
