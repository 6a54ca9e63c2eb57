// POST /v1/cspace/2d: the union of obstacle (+) (reference - robot).
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {

namespace gm = cspace::geometry;

Json HandleCspace2d(const Json& body, const ApiLimits& limits) {
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const Json& obstacles_json = reader.Required("obstacles");
  if (!obstacles_json.is_array())
    throw SchemaViolation("/obstacles", "expected an array of polygons");
  std::vector<gm::PolygonWithHoles> obstacles;
  std::vector<std::string> pointers;
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < obstacles_json.size(); ++i) {
    pointers.push_back("/obstacles/" + std::to_string(i));
    obstacles.push_back(
        DecodePolygon(obstacles_json[i], pointers.back(), limits.max_vertices_per_polygon));
    vertices += CountVertices(obstacles.back());
    CheckRequestVertices(vertices, limits);
  }
  const gm::PolygonWithHoles robot =
      DecodePolygon(reader.Required("robot"), "/robot", limits.max_vertices_per_polygon);
  gm::Point2 reference{0.0, 0.0};
  if (const Json* r = reader.Optional("reference")) reference = DecodePoint2(*r, "/reference");
  const gm::Deadline deadline = ReadDeadline(reader, limits);
  reader.Finish();
  CheckRequestVertices(vertices + CountVertices(robot), limits);

  pointers.push_back("/robot");
  const int robot_input = static_cast<int>(obstacles.size());
  const gm::PolygonWithHoles reflected =
      gm::ReflectAboutReference(ValidOrThrow(robot, robot_input, pointers), reference);

  gm::MinkowskiOptions options;
  options.deadline = deadline;
  gm::MinkowskiStats totals;
  std::vector<gm::PolygonWithHoles> sums;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const gm::PolygonWithHoles valid = ValidOrThrow(obstacles[i], static_cast<int>(i), pointers);
    auto sum = gm::MinkowskiSum(valid, reflected, options);
    if (!sum.ok()) ThrowComputationError(sum.error(), pointers);
    const gm::MinkowskiStats& s = sum.value().stats;
    totals.convolution_segments += s.convolution_segments;
    totals.intersections += s.intersections;
    totals.faces += s.faces;
    for (gm::PolygonWithHoles& p : sum.value().polygons) sums.push_back(std::move(p));
  }
  // One obstacle's sum is already disjoint polygons; several may overlap.
  gm::PolygonSet c_obstacles;
  if (obstacles.size() <= 1) {
    c_obstacles = std::move(sums);
  } else {
    auto merged = gm::UnionPolygons(sums, options);
    if (!merged.ok()) ThrowComputationError(merged.error(), pointers);
    c_obstacles = std::move(merged).value();
  }
  Json out_obstacles = Json::array();
  for (const gm::PolygonWithHoles& p : c_obstacles) out_obstacles.push_back(EncodePolygon(p));
  return {{"obstacles", std::move(out_obstacles)},
          {"area", gm::Area(c_obstacles)},
          {"stats",
           {{"obstacles", obstacles.size()},
            {"components", c_obstacles.size()},
            {"convolution_segments", totals.convolution_segments},
            {"intersections", totals.intersections},
            {"faces", totals.faces},
            {"elapsed_ms", ElapsedMs(start)}}}};
}

}  // namespace cspace::server::internal
