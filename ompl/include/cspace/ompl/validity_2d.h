#pragma once
// OMPL on our exact C-space: a translating robot's 2D C-space, held in
// process, as OMPL's StateValidityChecker and MotionValidator. Validity is
// exact containment (planner::FreeSpace2d): no state OMPL calls valid lies in
// or on a C-obstacle, and no motion it calls valid touches one, whatever the
// resolution (OMPL's DiscreteMotionValidator only samples the motion).
//
// States are RealVectorStateSpace(2) states: the placement of the robot's
// reference point. Everything here is const after construction: thread-safe,
// as OMPL's multi-threaded planners require.

#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "cspace/geometry/types_2d.h"
#include "cspace/planner/free_space_2d.h"
#include "cspace/planner/point_query_2d.h"

namespace cspace::ompl_adapter {

// The two exact structures the checkers share.
struct Cspace2dIndex {
  // From disjoint C-obstacles (a C-space union, geometry::Cspace2::obstacles).
  // O(n log n) (the clearance index's k-d tree).
  explicit Cspace2dIndex(const geometry::PolygonSet& c_obstacles);
  planner::FreeSpace2d free;
  planner::ClearanceIndex2d clearance;
};

class ValidityChecker2d : public ::ompl::base::StateValidityChecker {
 public:
  ValidityChecker2d(const ::ompl::base::SpaceInformationPtr& si,
                    std::shared_ptr<const Cspace2dIndex> index);
  // Outside every closed C-obstacle (FreeSpace2d::Free).
  bool isValid(const ::ompl::base::State* state) const override;
  // The distance to the nearest C-obstacle boundary, negative inside (OMPL's
  // sign convention), from the point query's index.
  double clearance(const ::ompl::base::State* state) const override;

 private:
  std::shared_ptr<const Cspace2dIndex> index_;
};

class MotionValidator2d : public ::ompl::base::MotionValidator {
 public:
  MotionValidator2d(const ::ompl::base::SpaceInformationPtr& si,
                    std::shared_ptr<const Cspace2dIndex> index);
  // The closed segment meets no C-obstacle (FreeSpace2d::FreeMotion), exact.
  bool checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2) const override;
  // As above; when invalid, last_valid receives a state on the motion and
  // its fraction t such that the segment from s1 to it is exactly free
  // (bisection to 2^-30 of the motion; t = 0 when s1 itself is invalid).
  bool checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2,
                   std::pair<::ompl::base::State*, double>& last_valid) const override;

 private:
  std::shared_ptr<const Cspace2dIndex> index_;
};

// A SpaceInformation over the box [lo, hi] of R^2 with both checkers
// installed, set up and ready for a planner.
::ompl::base::SpaceInformationPtr MakeSpaceInformation(std::shared_ptr<const Cspace2dIndex> index,
                                                       geometry::Point2 lo, geometry::Point2 hi);

// Runs `planner` (built on si) from start to goal for up to `seconds`,
// minimising path length, and returns the waypoints (simplified by OMPL's
// PathSimplifier when `simplify`), or nothing without an exact solution.
std::vector<geometry::Point2> SolvePath(const ::ompl::base::SpaceInformationPtr& si,
                                        const ::ompl::base::PlannerPtr& planner,
                                        geometry::Point2 start, geometry::Point2 goal,
                                        double seconds, bool simplify);

}  // namespace cspace::ompl_adapter
