#include "cspace/ompl/validity_2d.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <span>
#include <vector>

#include "solve_path.h"

namespace cspace::ompl_adapter {
namespace {

geometry::Point2 PointOf(const ::ompl::base::State* state) {
  const auto* s = state->as<::ompl::base::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

}  // namespace

Cspace2dIndex::Cspace2dIndex(const geometry::PolygonSet& c_obstacles)
    : free(c_obstacles), clearance(c_obstacles) {}

ValidityChecker2d::ValidityChecker2d(const ::ompl::base::SpaceInformationPtr& si,
                                     std::shared_ptr<const Cspace2dIndex> index)
    : ::ompl::base::StateValidityChecker(si), index_(std::move(index)) {
  specs_.clearanceComputationType =
      ::ompl::base::StateValidityCheckerSpecs::ClearanceComputationType::EXACT;
}

bool ValidityChecker2d::isValid(const ::ompl::base::State* state) const {
  return index_->free.Free(PointOf(state));
}

double ValidityChecker2d::clearance(const ::ompl::base::State* state) const {
  const geometry::Point2 p = PointOf(state);
  std::vector<char> inside;
  std::vector<double> distance;
  index_->clearance.Query(std::span<const geometry::Point2>(&p, 1), inside, distance);
  return inside[0] ? -distance[0] : distance[0];
}

MotionValidator2d::MotionValidator2d(const ::ompl::base::SpaceInformationPtr& si,
                                     std::shared_ptr<const Cspace2dIndex> index)
    : ::ompl::base::MotionValidator(si), index_(std::move(index)) {}

bool MotionValidator2d::checkMotion(const ::ompl::base::State* s1,
                                    const ::ompl::base::State* s2) const {
  // OMPL's own validators count valid and invalid motions in plain members;
  // this one does not, so concurrent planner threads share nothing mutable.
  return index_->free.FreeMotion(PointOf(s1), PointOf(s2));
}

bool MotionValidator2d::checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2,
                                    std::pair<::ompl::base::State*, double>& last_valid) const {
  const geometry::Point2 a = PointOf(s1), b = PointOf(s2);
  if (index_->free.FreeMotion(a, b)) return true;
  // Bisection on the exactly free prefix [a, a + t (b - a)].
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 30 && index_->free.Free(a); ++k) {
    const double mid = (lo + hi) / 2;
    const geometry::Point2 m{a.x + mid * (b.x - a.x), a.y + mid * (b.y - a.y)};
    (index_->free.FreeMotion(a, m) ? lo : hi) = mid;
  }
  if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
  last_valid.second = lo;
  return false;
}

::ompl::base::SpaceInformationPtr MakeSpaceInformation(std::shared_ptr<const Cspace2dIndex> index,
                                                       geometry::Point2 lo, geometry::Point2 hi) {
  auto space = std::make_shared<::ompl::base::RealVectorStateSpace>(2);
  ::ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(0, lo.x);
  bounds.setLow(1, lo.y);
  bounds.setHigh(0, hi.x);
  bounds.setHigh(1, hi.y);
  space->setBounds(bounds);
  auto si = std::make_shared<::ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker2d>(si, index));
  si->setMotionValidator(std::make_shared<MotionValidator2d>(si, index));
  si->setup();
  return si;
}

std::vector<geometry::Point2> SolvePath(const ::ompl::base::SpaceInformationPtr& si,
                                        const ::ompl::base::PlannerPtr& planner,
                                        geometry::Point2 start, geometry::Point2 goal,
                                        double seconds, bool simplify) {
  namespace ob = ::ompl::base;
  ob::ScopedState<ob::RealVectorStateSpace> a(si->getStateSpace()), b(si->getStateSpace());
  a[0] = start.x;
  a[1] = start.y;
  b[0] = goal.x;
  b[1] = goal.y;
  return detail::SolveStates(si, planner, a.get(), b.get(), seconds, simplify, PointOf);
}

}  // namespace cspace::ompl_adapter
