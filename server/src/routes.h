#pragma once
// Internal: the route handlers. Each takes the parsed body and returns the
// 200 response document, or throws Problem.

#include <string>
#include <vector>

#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/server/api.h"
#include "cspace/server/json_codec.h"

namespace cspace::server::internal {

Json HandleHealth(const Json& body, const ApiLimits& limits);
Json HandleMinkowski2d(const Json& body, const ApiLimits& limits);
Json HandleCspace2d(const Json& body, const ApiLimits& limits);
Json HandlePlan2d(const Json& body, const ApiLimits& limits);
Json HandleMinkowski3d(const Json& body, const ApiLimits& limits);
Json HandleCspace3d(const Json& body, const ApiLimits& limits);

// Shared by the C-space and planning routes.
struct Cspace2d {
  geometry::PolygonSet obstacles;
  geometry::MinkowskiStats totals;
};
// Decodes "/obstacles", appending each one's pointer; counts vertices against the limit.
std::vector<geometry::PolygonWithHoles> DecodeObstacles(const Json& list, const ApiLimits& limits,
                                                        std::vector<std::string>& pointers,
                                                        std::size_t& vertices);
// The union of obstacle (+) (reference - robot); pointers: obstacles, then the robot.
Cspace2d ComputeCspace2d(const std::vector<geometry::PolygonWithHoles>& obstacles,
                         const geometry::PolygonWithHoles& robot, geometry::Point2 reference,
                         const geometry::MinkowskiOptions& options,
                         const std::vector<std::string>& pointers);

}  // namespace cspace::server::internal
