#pragma once
// The C-space of a convex-parts robot translating among convex-parts
// obstacles in 3D, as a library object: what the 3D routes, stored scenes and
// benches build and the 3D planner reads.

#include <cstddef>
#include <vector>

#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// Every part of a (+) every part of b, in that order (a-major).
struct PartSums3 {
  std::vector<Polytope3> sums;
  std::vector<double> volumes;  // of each sum
  Minkowski3Stats totals;       // every statistic summed over the pairs
};

// ConvexMinkowskiSum3 of each pair of parts, the pairs sharing one budget of
// options.max_overlay_edges. Preconditions: every part satisfies the
// Polytope3 invariants. O(sum over pairs of their overlay). Errors:
// kCancelled, kLimitExceeded.
Result<PartSums3> SumConvexParts3(const std::vector<Polytope3>& a, const std::vector<Polytope3>& b,
                                  const Minkowski3Options& options = {});

struct Cspace3 {
  // Convex C-obstacles: part p of obstacle source[k] (+) (reference - robot
  // part r), for every p and r; a placement of the reference point is free
  // exactly when it lies in none of their interiors.
  std::vector<Polytope3> obstacles;
  std::vector<double> volumes;  // of each C-obstacle
  std::vector<int> source;      // the input obstacle of each C-obstacle
  std::size_t obstacle_count = 0;
  Minkowski3Stats totals;
};

// The C-space of `robot` (its convex parts; reference point `reference`)
// among `obstacles` (each its convex parts). Inputs are numbered for errors as
// in 2D (RobotInput / ReferenceInput, result.h).
//
// Computed as (O (+) -R) + reference: negation is exact, so each sum sees the
// robot's own shape however far the reference is, and the one rounding of the
// translation is bounded by the scale check (precision.h), which refuses with
// kPrecisionExceeded a scene too far from the origin for the robot's size.
// Each sum is Bekker & Roerdink's method 4 (ConvexMinkowskiSum3).
// Preconditions: every part satisfies the Polytope3 invariants
// (ConvexHull3 / ValidateConvexPolytope). Errors: kPrecisionExceeded,
// kCancelled, kLimitExceeded (options.max_overlay_edges over all pairs).
Result<Cspace3> BuildCspace3(const std::vector<std::vector<Polytope3>>& obstacles,
                             const std::vector<Polytope3>& robot, Point3 reference,
                             const Minkowski3Options& options = {});

}  // namespace cspace::geometry
