#include "cspace/geometry/convex_hull_2d.h"

#include <algorithm>

#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry {

Ring ConvexHull2(std::vector<Point2> points) {
  std::sort(points.begin(), points.end(), LexLess);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Ring hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Orientation(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  // The upper chain, back from the last point; `lower` keeps the lower one.
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Orientation(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

}  // namespace cspace::geometry
