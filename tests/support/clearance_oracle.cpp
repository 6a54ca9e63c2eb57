#include "clearance_oracle.h"

#include <algorithm>
#include <cmath>

#include "cspace/geometry/predicates_2d.h"

namespace cspace::testing {
namespace {

double SegmentDistance(geometry::Point2 p, geometry::Point2 a, geometry::Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

}  // namespace

Clearance BruteForceClearance(const geometry::PolygonSet& set, geometry::Point2 p) {
  Clearance c{false, INFINITY};
  auto ring_distance = [&](const geometry::Ring& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      c.distance = std::min(c.distance, SegmentDistance(p, r[k], r[(k + 1) % r.size()]));
    }
  };
  for (const auto& poly : set) {
    bool here = geometry::LocatePoint(p, poly.outer) != geometry::PointLocation::kOutside;
    for (const auto& hole : poly.holes) {
      if (geometry::LocatePoint(p, hole) == geometry::PointLocation::kInside) here = false;
    }
    c.inside = c.inside || here;
    ring_distance(poly.outer);
    for (const auto& hole : poly.holes) ring_distance(hole);
  }
  return c;
}

}  // namespace cspace::testing
