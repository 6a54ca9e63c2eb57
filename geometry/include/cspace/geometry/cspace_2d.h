#pragma once
// The C-space of a polygonal robot translating among polygonal obstacles, as
// a library object: what every 2D use case (the C-space and planning routes,
// stored scenes, benches) builds and every query reads.

#include <cstddef>
#include <vector>

#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

struct Cspace2 {
  // Disjoint C-obstacles: the union over i of obstacles[i] (+) (reference - robot),
  // as polygons with holes. A placement of the reference point is free exactly
  // when it lies outside every one of them (boundaries are contact).
  PolygonSet obstacles;
  std::size_t obstacle_count = 0;  // input obstacles
  // Summed over the obstacles: convolution_segments, intersections, faces.
  MinkowskiStats totals;
  // Of the build's time, how much went to validating the inputs (robot,
  // reflected robot, obstacles), in milliseconds: what a service reports as
  // validation apart from the computation.
  double validate_ms = 0.0;
};

// The C-space of `robot` (reference point `reference`) among `obstacles`.
//
// Steps: validate the robot (ValidatePolygon); refuse, with
// kPrecisionExceeded, a scene too far from the origin for the robot's size
// (precision.h) or a reflection that rounding folds; reflect the robot about
// the reference (exact negation, then one rounding per vertex); validate
// each obstacle and sum it with the reflected robot (MinkowskiSum: Lee, Kim &
// Elber §3, convolution with winding-number trimming); union the sums of
// several obstacles (UnionPolygons). Inputs need not be validated; every
// error names its input (RobotInput / ReferenceInput, result.h), ring and
// vertex.
// Cost: the sums' (O(nm) convolution segments each, plus the arrangement) and
// the union's. Errors: the validation statuses, kPrecisionExceeded,
// kCancelled (options.deadline), kLimitExceeded (options' budgets).
Result<Cspace2> BuildCspace2(const std::vector<PolygonWithHoles>& obstacles,
                             const PolygonWithHoles& robot, Point2 reference,
                             const MinkowskiOptions& options = {});

}  // namespace cspace::geometry
