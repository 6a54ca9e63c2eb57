#pragma once
// OMPL on our SE(2) orientation layers (geometry/cspace_se2.h): a robot that
// translates and turns, as OMPL's StateValidityChecker and MotionValidator
// over SE2StateSpace states (x, y, yaw).
//
// Layer i's C-obstacles hold every placement at which the robot, at some
// heading of interval i, meets an obstacle. A state is valid when it is free
// in its heading's layer: conservative, exact against that layer. A motion
// moves as SE2StateSpace::interpolate moves it (x and y linear, yaw linear
// the shorter way round); it is cut where its heading crosses from one
// layer's interval to the next, and each piece, a segment at headings of one
// interval, is checked exactly against that layer (FreeSpace2d::FreeMotion).
// So a motion called valid is free at every heading it passes through, not
// only at sampled states, as OMPL's DiscreteMotionValidator checks them.
// Everything is const after construction: thread-safe.

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "cspace/geometry/result.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/planner/free_space_2d.h"
#include "cspace/planner/plan_se2.h"

namespace cspace::ompl_adapter {

class Se2LayersIndex {
 public:
  // The layers of `robot` (turning about `reference`) among `obstacles` on
  // `headings` headings (geometry::BuildCspaceSe2 on up to `threads`
  // threads), the robot grown by `margin`: 2^-48 of the largest coordinate
  // of the box [lo, hi], which covers the rounding of the positions a motion
  // is cut at. Errors: BuildCspaceSe2's.
  static geometry::Result<std::shared_ptr<const Se2LayersIndex>> Build(
      const std::vector<geometry::RoundedShape2>& obstacles, const geometry::RoundedShape2& robot,
      geometry::Point2 reference, std::size_t headings, double tolerance, geometry::Point2 lo,
      geometry::Point2 hi, int threads = 1);

  std::size_t headings() const { return layers_.size(); }

  // Free in the layer of its heading (geometry::LayerOf).
  bool Free(const planner::Pose2& pose) const;
  // The motion from a to b as SE2StateSpace interpolates it, piece by piece
  // against the layers its headings cross: each piece (widened by a little
  // in its parameter, so that neighbouring pieces overlap past the rounding
  // of the cut) against the layer of its middle heading, and the first and
  // last pieces also against their end's layer. O(pieces x FreeMotion).
  bool FreeMotion(const planner::Pose2& a, const planner::Pose2& b) const;

 private:
  explicit Se2LayersIndex(std::vector<planner::FreeSpace2d> layers) : layers_(std::move(layers)) {}
  std::vector<planner::FreeSpace2d> layers_;
};

class ValidityCheckerSe2 : public ::ompl::base::StateValidityChecker {
 public:
  ValidityCheckerSe2(const ::ompl::base::SpaceInformationPtr& si,
                     std::shared_ptr<const Se2LayersIndex> index);
  bool isValid(const ::ompl::base::State* state) const override;

 private:
  std::shared_ptr<const Se2LayersIndex> index_;
};

class MotionValidatorSe2 : public ::ompl::base::MotionValidator {
 public:
  MotionValidatorSe2(const ::ompl::base::SpaceInformationPtr& si,
                     std::shared_ptr<const Se2LayersIndex> index);
  bool checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2) const override;
  // As above; when invalid, last_valid receives a state on the motion and
  // its fraction t such that the motion from s1 to it is free (bisection to
  // 2^-30 of the motion; t = 0 when s1 itself is invalid).
  bool checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2,
                   std::pair<::ompl::base::State*, double>& last_valid) const override;

 private:
  std::shared_ptr<const Se2LayersIndex> index_;
};

// A SpaceInformation over SE2StateSpace with x, y in the box [lo, hi] and
// both checkers installed, set up.
::ompl::base::SpaceInformationPtr MakeSpaceInformationSe2(
    std::shared_ptr<const Se2LayersIndex> index, geometry::Point2 lo, geometry::Point2 hi);

// Runs `planner` (built on si) from start to goal for up to `seconds`,
// minimising path length, and returns the states (simplified by OMPL's
// PathSimplifier when `simplify`), or nothing without an exact solution.
std::vector<planner::Pose2> SolvePathSe2(const ::ompl::base::SpaceInformationPtr& si,
                                         const ::ompl::base::PlannerPtr& planner,
                                         const planner::Pose2& start, const planner::Pose2& goal,
                                         double seconds, bool simplify);

}  // namespace cspace::ompl_adapter
