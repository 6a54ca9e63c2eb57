#pragma once
// Internal: turns between orientation layers, shared by the SE(2) planners
// among polygons and on occupancy grids (plan_se2.h).

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "cspace/geometry/cspace_se2.h"

namespace cspace::planner::detail {

// The signed turn d the shorter way, in (-pi, pi].
inline double Wrap(double d) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  d = std::remainder(d, kTwoPi);
  return d <= -std::numbers::pi ? d + kTwoPi : d;
}

// Whether a turn from heading a to b in place (the shorter way, at most one
// step of k layers plus rounding) keeps free_in(layer) for every layer its
// headings cross: those of a and b and any between, which their intervals
// cover.
template <class FreeIn>
bool TurnFree(std::size_t k, double a, double b, FreeIn&& free_in) {
  const double d = Wrap(b - a);
  const double step = 2 * std::numbers::pi / static_cast<double>(k);
  if (std::fabs(d) > step * (1 + 1e-9)) return false;
  const std::size_t to = geometry::LayerOf(b, k);
  std::size_t layer = geometry::LayerOf(a, k);
  for (int guard = 0; guard < 3; ++guard) {
    if (!free_in(layer)) return false;
    if (layer == to) return true;
    layer = d > 0 ? (layer + 1) % k : (layer + k - 1) % k;
  }
  return false;
}

// What turns cost in a search over k layers, at `per_radian`: a turn to a
// neighbouring layer, and from each layer to `goal_layer` the shorter way
// (the heuristic's turning part, a lower bound of the turns still to come).
struct TurnCosts {
  double step = 0.0;
  std::vector<double> to_goal;
};
inline TurnCosts MakeTurnCosts(std::size_t k, std::size_t goal_layer, double per_radian) {
  TurnCosts out{per_radian * 2 * std::numbers::pi / static_cast<double>(k), {}};
  for (std::size_t i = 0; i < k; ++i) {
    out.to_goal.push_back(per_radian * std::fabs(Wrap(geometry::LayerHeading(goal_layer, k) -
                                                      geometry::LayerHeading(i, k))));
  }
  return out;
}

}  // namespace cspace::planner::detail
