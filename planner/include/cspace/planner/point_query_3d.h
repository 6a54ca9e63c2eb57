#pragma once
// Validity checking against convex 3D C-obstacles (the 3D analogue of
// ClearanceIndex2d).

#include <memory>
#include <span>
#include <vector>

#include "cspace/geometry/types_3d.h"

namespace cspace::planner {

class ClearanceIndex3d {
 public:
  // Precondition: the Polytope3 invariants (e.g. ConvexMinkowskiSum3 output).
  explicit ClearanceIndex3d(const std::vector<geometry::Polytope3>& c_obstacles);
  ~ClearanceIndex3d();
  ClearanceIndex3d(const ClearanceIndex3d&) = delete;
  ClearanceIndex3d& operator=(const ClearanceIndex3d&) = delete;

  // inside: the point lies in some C-obstacle (closed; exact,
  // ConvexObstacle3::Contains). distance: outside every C-obstacle, the
  // Euclidean distance to the nearest one (the nearest point lies on a face
  // the point sees: its plane, or one of its edges); inside, the depth below
  // the boundary of the deepest C-obstacle containing it (the distance to its
  // nearest face plane), which is a lower bound of the distance to the union's
  // boundary and equal to it when one C-obstacle holds the point. C-obstacles
  // whose bounding box is farther than the best distance so far are skipped.
  void Query(std::span<const geometry::Point3> points, std::vector<char>& inside,
             std::vector<double>& distance, int threads = 1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cspace::planner
