#pragma once
// How far from the origin a C-space can be computed faithfully in doubles.
//
// C-obstacle vertices are doubles; near magnitude M adjacent doubles are
// about M * 2^-52 apart, so a robot of side s placed at M keeps its shape
// only while M is small against s / 2^-52. A reference point of 1e16 with a
// unit robot rounds the reflected robot flat (the C-obstacle vanishes: a
// false "free"). The C-space routes refuse such requests instead:
// M <= kMaxScaleRatio * s, so doubles there are at most s / 256 apart.

#include <cstddef>
#include <vector>

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

inline constexpr double kMaxScaleRatio = 0x1p44;  // 1.76e13

struct ScaleReport {
  double magnitude = 0;  // bound on |coordinate| of every C-obstacle vertex
  double side = 0;       // the robot's smallest bounding-box side (over its parts, in 3D)
  int largest = -1;      // the obstacle whose coordinates dominate, or -1: the reference
  bool faithful() const { return magnitude <= kMaxScaleRatio * side; }
};

// Scale of obstacle (+) (reference - robot) for every obstacle. O(n).
ScaleReport MeasureCspaceScale(const std::vector<PolygonWithHoles>& obstacles,
                               const PolygonWithHoles& robot, Point2 reference);
ScaleReport MeasureCspaceScale(const std::vector<std::vector<Polytope3>>& obstacles,
                               const std::vector<Polytope3>& robot, Point3 reference);

// The refusal of an unfaithful scale: kPrecisionExceeded naming the obstacle
// whose coordinates dominate (input scale.largest) or else the reference
// (ReferenceInput(obstacle_count), result.h).
Error ScaleError(const ScaleReport& scale, std::size_t obstacle_count);

// True when reference - p is exact for every vertex p (no rounding). O(n).
bool ReflectionIsExact(const PolygonWithHoles& robot, Point2 reference);

}  // namespace cspace::geometry
