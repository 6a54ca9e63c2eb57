#include "cspace/geometry/precision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "expansion.h"

namespace cspace::geometry {
namespace {

double MaxAbs(const Ring& ring) {
  double m = 0;
  for (const Point2& p : ring) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  return m;
}

double MaxAbs(const PolygonWithHoles& p) {
  double m = MaxAbs(p.outer);
  for (const Ring& h : p.holes) m = std::max(m, MaxAbs(h));
  return m;
}

double MaxAbs(const Polytope3& p) {
  double m = 0;
  for (const Point3& v : p.vertices)
    m = std::max({m, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  return m;
}

double SmallestSide(const Ring& ring) {
  if (ring.empty()) return 0;
  double x0 = ring[0].x, x1 = x0, y0 = ring[0].y, y1 = y0;
  for (const Point2& p : ring) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  return std::min(x1 - x0, y1 - y0);
}

double SmallestSide(const Polytope3& p) {
  if (p.vertices.empty()) return 0;
  Point3 lo = p.vertices[0], hi = lo;
  for (const Point3& v : p.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  return std::min({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
}

// The report from each obstacle's largest |coordinate|, the reference's and
// the robot's, and the robot's smallest side.
ScaleReport Report(const std::vector<double>& obstacle_max, double reference_max, double robot_max,
                   double side) {
  ScaleReport r;
  double largest = reference_max, obstacles = 0;
  for (std::size_t i = 0; i < obstacle_max.size(); ++i) {
    obstacles = std::max(obstacles, obstacle_max[i]);
    if (obstacle_max[i] > largest) largest = obstacle_max[i], r.largest = static_cast<int>(i);
  }
  r.magnitude = obstacles + reference_max + robot_max;
  r.side = side;
  return r;
}

}  // namespace

ScaleReport MeasureCspaceScale(const std::vector<PolygonWithHoles>& obstacles,
                               const PolygonWithHoles& robot, Point2 reference) {
  std::vector<double> obstacle_max;
  for (const PolygonWithHoles& o : obstacles) obstacle_max.push_back(MaxAbs(o));
  return Report(obstacle_max, std::max(std::fabs(reference.x), std::fabs(reference.y)),
                MaxAbs(robot), SmallestSide(robot.outer));
}

ScaleReport MeasureCspaceScale(const std::vector<std::vector<Polytope3>>& obstacles,
                               const std::vector<Polytope3>& robot, Point3 reference) {
  std::vector<double> obstacle_max;
  for (const std::vector<Polytope3>& parts : obstacles) {
    double m = 0;
    for (const Polytope3& part : parts) m = std::max(m, MaxAbs(part));
    obstacle_max.push_back(m);
  }
  double robot_max = 0, side = robot.empty() ? 0 : HUGE_VAL;
  for (const Polytope3& part : robot) {
    robot_max = std::max(robot_max, MaxAbs(part));
    side = std::min(side, SmallestSide(part));
  }
  return Report(obstacle_max,
                std::max({std::fabs(reference.x), std::fabs(reference.y), std::fabs(reference.z)}),
                robot_max, side);
}

bool ReflectionIsExact(const PolygonWithHoles& robot, Point2 reference) {
  auto exact = [&](const Ring& ring) {
    return std::all_of(ring.begin(), ring.end(), [&](const Point2& p) {
      return detail::ExactDifference(reference.x, p.x) && detail::ExactDifference(reference.y, p.y);
    });
  };
  return exact(robot.outer) && std::all_of(robot.holes.begin(), robot.holes.end(), exact);
}

Error ScaleError(const ScaleReport& scale, std::size_t obstacle_count) {
  const int input = scale.largest >= 0 && scale.largest < static_cast<int>(obstacle_count)
                        ? scale.largest
                        : ReferenceInput(obstacle_count);
  char detail[400];
  std::snprintf(detail, sizeof detail,
                "the C-obstacles reach coordinates of %.3g, more than 2^44 (%.3g) times the "
                "robot's smallest side %.3g: doubles there are too far apart to keep the robot's "
                "shape; move the scene or the reference nearer the origin, or use a larger unit",
                scale.magnitude, kMaxScaleRatio, scale.side);
  return Error{Status::kPrecisionExceeded, detail, {Location{input, Location::kOuterRing, -1}}};
}

}  // namespace cspace::geometry
