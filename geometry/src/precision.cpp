#include "cspace/geometry/precision.h"

#include <algorithm>
#include <cmath>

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

// a - b rounded, and whether it was exact (Knuth's TwoSum error is zero).
bool ExactDifference(double a, double b) {
  const double s = a - b;
  const double bv = s - a;
  const double av = s - bv;
  return (a - av) + (-b - bv) == 0;
}

}  // namespace

ScaleReport MeasureCspaceScale(const std::vector<PolygonWithHoles>& obstacles,
                               const PolygonWithHoles& robot, Point2 reference) {
  ScaleReport r;
  const double ref = std::max(std::fabs(reference.x), std::fabs(reference.y));
  double largest = ref, obstacle_max = 0;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const double m = MaxAbs(obstacles[i]);
    obstacle_max = std::max(obstacle_max, m);
    if (m > largest) largest = m, r.largest = static_cast<int>(i);
  }
  r.magnitude = obstacle_max + ref + MaxAbs(robot);
  r.side = SmallestSide(robot.outer);
  return r;
}

ScaleReport MeasureCspaceScale(const std::vector<std::vector<Polytope3>>& obstacles,
                               const std::vector<Polytope3>& robot, Point3 reference) {
  ScaleReport r;
  const double ref =
      std::max({std::fabs(reference.x), std::fabs(reference.y), std::fabs(reference.z)});
  double largest = ref, obstacle_max = 0;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    double m = 0;
    for (const Polytope3& part : obstacles[i]) m = std::max(m, MaxAbs(part));
    obstacle_max = std::max(obstacle_max, m);
    if (m > largest) largest = m, r.largest = static_cast<int>(i);
  }
  double robot_max = 0;
  r.side = robot.empty() ? 0 : HUGE_VAL;
  for (const Polytope3& part : robot) {
    robot_max = std::max(robot_max, MaxAbs(part));
    r.side = std::min(r.side, SmallestSide(part));
  }
  r.magnitude = obstacle_max + ref + robot_max;
  return r;
}

bool ReflectionIsExact(const PolygonWithHoles& robot, Point2 reference) {
  auto exact = [&](const Ring& ring) {
    return std::all_of(ring.begin(), ring.end(), [&](const Point2& p) {
      return ExactDifference(reference.x, p.x) && ExactDifference(reference.y, p.y);
    });
  };
  return exact(robot.outer) && std::all_of(robot.holes.begin(), robot.holes.end(), exact);
}

}  // namespace cspace::geometry
