// POST /v1/cspace/2d: the union of obstacle (+) (reference - robot).
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/measure_2d.h"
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

gm::Cspace2 ComputeCspace2d(const std::vector<gm::PolygonWithHoles>& obstacles,
                            const gm::PolygonWithHoles& robot, gm::Point2 reference,
                            const gm::MinkowskiOptions& options, std::vector<std::string> pointers,
                            RequestTimes* times) {
  pointers.push_back("/reference");  // input n + 1 of BuildCspace2
  auto cspace = gm::BuildCspace2(obstacles, robot, reference, options);
  if (!cspace.ok()) ThrowComputationError(cspace.error(), pointers);
  if (times) times->validate_ms += cspace.value().validate_ms;
  return std::move(cspace).value();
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
  const gm::MinkowskiOptions options = SumOptions(limits, ReadDeadline(reader, ctx));
  reader.Finish();
  CheckRequestVertices(vertices + CountVertices(robot), limits);
  pointers.push_back("/robot");
  const gm::Cspace2 cspace =
      ComputeCspace2d(obstacles, robot, reference, options, pointers, ctx.times);

  return {{"obstacles", EncodePolygonSetPacked(cspace.obstacles)},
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
