#include "cspace/ompl/validity_se2.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cspace/geometry/cspace_se2.h"
#include "solve_path.h"

namespace cspace::ompl_adapter {
namespace {

namespace ob = ::ompl::base;
constexpr double kPi = std::numbers::pi;

planner::Pose2 PoseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {{s->getX(), s->getY()}, s->getYaw()};
}

// The heading change SO2StateSpace::interpolate makes from `from` to `to`:
// the difference, the shorter way round when it is more than half a turn.
double TurnOf(double from, double to) {
  const double diff = to - from;
  if (std::fabs(diff) <= kPi) return diff;
  return diff > 0 ? diff - 2 * kPi : diff + 2 * kPi;
}

}  // namespace

geometry::Result<std::shared_ptr<const Se2LayersIndex>> Se2LayersIndex::Build(
    const std::vector<geometry::RoundedShape2>& obstacles, const geometry::RoundedShape2& robot,
    geometry::Point2 reference, std::size_t headings, double tolerance, geometry::Point2 lo,
    geometry::Point2 hi, int threads) {
  const double extent =
      std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(hi.x), std::fabs(hi.y), 1.0});
  const double margin = extent * 0x1p-48;
  geometry::RoundedShape2 grown = robot;
  grown.radius += margin;
  auto layers =
      geometry::BuildCspaceSe2(obstacles, grown, reference, headings, tolerance, {}, threads);
  if (!layers.ok()) return layers.error();
  std::vector<planner::FreeSpace2d> spaces;
  for (geometry::Cspace2& layer : layers.value().layers)
    spaces.emplace_back(std::move(layer.obstacles));
  return std::shared_ptr<const Se2LayersIndex>(new Se2LayersIndex(std::move(spaces)));
}

bool Se2LayersIndex::Free(const planner::Pose2& pose) const {
  return layers_[geometry::LayerOf(pose.theta, layers_.size())].Free(pose.p);
}

bool Se2LayersIndex::FreeMotion(const planner::Pose2& a, const planner::Pose2& b) const {
  const std::size_t k = layers_.size();
  const double d = TurnOf(a.theta, b.theta);
  // Where the heading a.theta + d t crosses a layer boundary (2 j + 1) pi / K.
  std::vector<double> cuts = {0.0};
  if (d != 0) {
    const double lo = std::min(a.theta, a.theta + d), hi = std::max(a.theta, a.theta + d);
    const double per = kPi / static_cast<double>(k);
    for (double j = std::ceil((lo / per - 1) / 2); (2 * j + 1) * per <= hi; ++j) {
      const double t = ((2 * j + 1) * per - a.theta) / d;
      if (t > 0 && t < 1) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
  }
  cuts.push_back(1.0);
  // Neighbouring pieces overlap by more than the rounding of a cut.
  const double overlap = d == 0 ? 0.0 : 1e-12 + 1e-13 / std::fabs(d);
  auto at = [&](double t) -> geometry::Point2 {
    if (t <= 0) return a.p;
    if (t >= 1) return b.p;
    return {a.p.x + (b.p.x - a.p.x) * t, a.p.y + (b.p.y - a.p.y) * t};
  };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const geometry::Point2 p = at(cuts[i] - overlap), q = at(cuts[i + 1] + overlap);
    const double middle = a.theta + d * (cuts[i] + cuts[i + 1]) / 2;
    // The piece's layer, and the endpoints' own on the first and last, each
    // once (no allocation: OMPL calls this for every edge it tries).
    std::size_t check[3], n = 0;
    auto add = [&](std::size_t layer) {
      if (std::find(check, check + n, layer) == check + n) check[n++] = layer;
    };
    add(geometry::LayerOf(middle, k));
    if (i == 0) add(geometry::LayerOf(a.theta, k));
    if (i + 2 == cuts.size()) add(geometry::LayerOf(b.theta, k));
    for (std::size_t c = 0; c < n; ++c) {
      if (!layers_[check[c]].FreeMotion(p, q)) return false;
    }
  }
  return true;
}

ValidityCheckerSe2::ValidityCheckerSe2(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const Se2LayersIndex> index)
    : ob::StateValidityChecker(si), index_(std::move(index)) {}

bool ValidityCheckerSe2::isValid(const ob::State* state) const {
  return index_->Free(PoseOf(state));
}

MotionValidatorSe2::MotionValidatorSe2(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const Se2LayersIndex> index)
    : ob::MotionValidator(si), index_(std::move(index)) {}

bool MotionValidatorSe2::checkMotion(const ob::State* s1, const ob::State* s2) const {
  return index_->FreeMotion(PoseOf(s1), PoseOf(s2));
}

bool MotionValidatorSe2::checkMotion(const ob::State* s1, const ob::State* s2,
                                     std::pair<ob::State*, double>& last_valid) const {
  const planner::Pose2 a = PoseOf(s1), b = PoseOf(s2);
  if (index_->FreeMotion(a, b)) return true;
  // Bisection on the free prefix, its end a state SE2StateSpace interpolates
  // (so that the prefix checked is the motion's own).
  ob::State* mid_state = si_->allocState();
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 30 && index_->Free(a); ++i) {
    const double mid = (lo + hi) / 2;
    si_->getStateSpace()->interpolate(s1, s2, mid, mid_state);
    (index_->FreeMotion(a, PoseOf(mid_state)) ? lo : hi) = mid;
  }
  si_->freeState(mid_state);
  if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
  last_valid.second = lo;
  return false;
}

ob::SpaceInformationPtr MakeSpaceInformationSe2(std::shared_ptr<const Se2LayersIndex> index,
                                                geometry::Point2 lo, geometry::Point2 hi) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, lo.x);
  bounds.setLow(1, lo.y);
  bounds.setHigh(0, hi.x);
  bounds.setHigh(1, hi.y);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityCheckerSe2>(si, index));
  si->setMotionValidator(std::make_shared<MotionValidatorSe2>(si, index));
  si->setup();
  return si;
}

std::vector<planner::Pose2> SolvePathSe2(const ob::SpaceInformationPtr& si,
                                         const ob::PlannerPtr& planner, const planner::Pose2& start,
                                         const planner::Pose2& goal, double seconds,
                                         bool simplify) {
  ob::ScopedState<ob::SE2StateSpace> a(si->getStateSpace()), b(si->getStateSpace());
  a->setXY(start.p.x, start.p.y);
  a->setYaw(start.theta);
  b->setXY(goal.p.x, goal.p.y);
  b->setYaw(goal.theta);
  return detail::SolveStates(si, planner, a.get(), b.get(), seconds, simplify, PoseOf);
}

}  // namespace cspace::ompl_adapter
