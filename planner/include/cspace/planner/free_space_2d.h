#pragma once
// Exact validity of configurations and straight motions of a translating
// robot, for sampling planners (the OMPL adapter, ompl/): a placement of the
// reference point is free exactly when it lies outside every closed
// C-obstacle, a straight motion when its closed segment meets none.

#include <cstdint>
#include <vector>

#include "cspace/geometry/bucket_grid_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::planner {

class FreeSpace2d {
 public:
  // The C-obstacles (any polygons with holes; they may overlap), bucketed by
  // bounding box on a grid of about 4 cells per polygon. O(n + cells).
  explicit FreeSpace2d(geometry::PolygonSet c_obstacles);

  // Whether p is outside every C-obstacle (its boundary counts as contact).
  // Examines the polygons whose boxes hold p, each by the exact winding
  // number (LocatePoint): O(their vertices). Thread-safe.
  bool Free(const geometry::Point2& p) const;

  // Whether the closed segment ab meets no C-obstacle: the polygons whose
  // boxes meet the cells along ab, each by exact segment predicates
  // (SegmentHitsPolygon). Thread-safe.
  bool FreeMotion(const geometry::Point2& a, const geometry::Point2& b) const;

  const geometry::PolygonSet& c_obstacles() const { return set_; }

 private:
  geometry::PolygonSet set_;
  std::vector<geometry::Box2> boxes_;
  geometry::Box2 extent_;
  geometry::BucketGrid grid_;
  geometry::CellBuckets buckets_;
};

}  // namespace cspace::planner
