// POST /v1/cspace/2d: the union of obstacle (+) (reference - robot).
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {

namespace gm = cspace::geometry;

std::vector<gm::PolygonWithHoles> DecodeObstacles(const Json& list, const ApiLimits& limits,
                                                  std::vector<std::string>& pointers,
                                                  std::size_t& vertices) {
  if (!list.is_array()) throw SchemaViolation("/obstacles", "expected an array of polygons");
  std::vector<gm::PolygonWithHoles> obstacles;
  for (std::size_t i = 0; i < list.size(); ++i) {
    pointers.push_back("/obstacles/" + std::to_string(i));
    obstacles.push_back(DecodePolygon(list[i], pointers.back(), limits.max_vertices_per_polygon));
    vertices += CountVertices(obstacles.back());
    CheckRequestVertices(vertices, limits);
  }
  return obstacles;
}

Cspace2d ComputeCspace2d(const std::vector<gm::PolygonWithHoles>& obstacles,
                         const gm::PolygonWithHoles& robot, gm::Point2 reference,
                         const gm::MinkowskiOptions& options,
                         const std::vector<std::string>& pointers) {
  const int robot_input = static_cast<int>(obstacles.size());
  const gm::PolygonWithHoles valid_robot = ValidOrThrow(robot, robot_input, pointers);
  CheckScaleOrThrow(gm::MeasureCspaceScale(obstacles, valid_robot, reference), pointers);
  const gm::PolygonWithHoles reflected = gm::ReflectAboutReference(valid_robot, reference);
  // Rounding reference - p can still fold a robot with features below the
  // doubles' spacing there; a valid reflection is the sum's precondition.
  if (!gm::ReflectionIsExact(valid_robot, reference) && !gm::ValidatePolygon(reflected).ok()) {
    throw PrecisionProblem("/reference",
                           "the robot reflected about the reference is not a valid polygon once "
                           "rounded to doubles; move the reference nearer the robot");
  }
  Cspace2d out;
  std::vector<gm::PolygonWithHoles> sums;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const gm::PolygonWithHoles valid = ValidOrThrow(obstacles[i], static_cast<int>(i), pointers);
    auto sum = gm::MinkowskiSum(valid, reflected, options);
    if (!sum.ok()) ThrowComputationError(sum.error(), pointers);
    const gm::MinkowskiStats& s = sum.value().stats;
    out.totals.convolution_segments += s.convolution_segments;
    out.totals.intersections += s.intersections;
    out.totals.faces += s.faces;
    for (gm::PolygonWithHoles& p : sum.value().polygons) sums.push_back(std::move(p));
  }
  // One obstacle's sum is already disjoint polygons; several may overlap.
  if (obstacles.size() <= 1) {
    out.obstacles = std::move(sums);
  } else {
    auto merged = gm::UnionPolygons(sums, options);
    if (!merged.ok()) ThrowComputationError(merged.error(), pointers);
    out.obstacles = std::move(merged).value();
  }
  return out;
}

Json HandleCspace2d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  std::vector<std::string> pointers;
  std::size_t vertices = 0;
  const std::vector<gm::PolygonWithHoles> obstacles =
      DecodeObstacles(reader.Required("obstacles"), limits, pointers, vertices);
  const gm::PolygonWithHoles robot =
      DecodePolygon(reader.Required("robot"), "/robot", limits.max_vertices_per_polygon);
  gm::Point2 reference{0.0, 0.0};
  if (const Json* r = reader.Optional("reference")) reference = DecodePoint2(*r, "/reference");
  gm::MinkowskiOptions options;
  options.deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  CheckRequestVertices(vertices + CountVertices(robot), limits);
  pointers.push_back("/robot");
  const Cspace2d cspace = ComputeCspace2d(obstacles, robot, reference, options, pointers);

  return {{"obstacles", EncodePolygonSet(cspace.obstacles)},
          {"area", gm::Area(cspace.obstacles)},
          {"stats",
           {{"obstacles", obstacles.size()},
            {"components", cspace.obstacles.size()},
            {"convolution_segments", cspace.totals.convolution_segments},
            {"intersections", cspace.totals.intersections},
            {"faces", cspace.totals.faces},
            {"elapsed_ms", ElapsedMs(start)}}}};
}

}  // namespace cspace::server::internal
