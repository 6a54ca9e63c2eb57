#include "cspace/geometry/cspace_2d.h"

#include <chrono>

#include "cspace/geometry/precision.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"

namespace cspace::geometry {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void AddTotals(const MinkowskiStats& s, MinkowskiStats& totals) {
  totals.convolution_segments += s.convolution_segments;
  totals.intersections += s.intersections;
  totals.faces += s.faces;
}

}  // namespace

Result<Cspace2> BuildCspace2(const std::vector<PolygonWithHoles>& obstacles,
                             const PolygonWithHoles& robot, Point2 reference,
                             const MinkowskiOptions& options) {
  const std::size_t n = obstacles.size();
  Cspace2 out;
  auto t0 = std::chrono::steady_clock::now();
  auto valid_robot = ValidatePolygon(robot, RobotInput(n));
  if (!valid_robot.ok()) return valid_robot.error();
  const ScaleReport scale = MeasureCspaceScale(obstacles, valid_robot.value(), reference);
  if (!scale.faithful()) return ScaleError(scale, n);
  const PolygonWithHoles reflected = ReflectAboutReference(valid_robot.value(), reference);
  // Rounding reference - p can still fold a robot with features below the
  // doubles' spacing there; a valid reflection is the sum's precondition.
  if (!ReflectionIsExact(valid_robot.value(), reference) && !ValidatePolygon(reflected).ok()) {
    return Error{Status::kPrecisionExceeded,
                 "the robot reflected about the reference is not a valid polygon once rounded "
                 "to doubles; move the reference nearer the robot",
                 {Location{ReferenceInput(n), Location::kOuterRing, -1}}};
  }
  out.validate_ms += MsSince(t0);
  out.obstacle_count = n;
  std::vector<PolygonWithHoles> sums;
  for (std::size_t i = 0; i < n; ++i) {
    t0 = std::chrono::steady_clock::now();
    auto valid = ValidatePolygon(obstacles[i], static_cast<int>(i));
    out.validate_ms += MsSince(t0);
    if (!valid.ok()) return valid.error();
    auto sum = MinkowskiSum(valid.value(), reflected, options);
    if (!sum.ok()) return sum.error();
    AddTotals(sum.value().stats, out.totals);
    for (PolygonWithHoles& p : sum.value().polygons) sums.push_back(std::move(p));
  }
  // One obstacle's sum is already disjoint polygons; several may overlap.
  if (n <= 1) {
    out.obstacles = std::move(sums);
    return out;
  }
  auto merged = UnionPolygons(sums, options);
  if (!merged.ok()) return merged.error();
  out.obstacles = std::move(merged).value();
  return out;
}

}  // namespace cspace::geometry
