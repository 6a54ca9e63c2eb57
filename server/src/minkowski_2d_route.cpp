// POST /v1/minkowski/2d
#include <chrono>

#include "cspace/geometry/convex_sum_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "routes.h"

namespace cspace::server::internal {

namespace gm = cspace::geometry;

Json HandleMinkowski2d(const Json& body, const ApiLimits& limits) {
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const gm::PolygonWithHoles a =
      DecodePolygon(reader.Required("a"), "/a", limits.max_vertices_per_polygon);
  const gm::PolygonWithHoles b =
      DecodePolygon(reader.Required("b"), "/b", limits.max_vertices_per_polygon);
  bool reflect_b = false;
  if (const Json* r = reader.Optional("reflect_b")) reflect_b = DecodeBool(*r, "/reflect_b");
  reader.Finish();
  if (CountVertices(a) + CountVertices(b) > limits.max_vertices_per_request) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the request has more vertices than the limit of " +
                      std::to_string(limits.max_vertices_per_request),
                  {{"", "too many vertices in the request"}}, "too_many_vertices");
  }

  const std::vector<std::string> inputs = {"/a", "/b"};
  auto valid_a = gm::ValidatePolygon(a, 0);
  if (!valid_a.ok()) throw GeometryProblem(valid_a.error(), inputs);
  auto valid_b = gm::ValidatePolygon(b, 1);
  if (!valid_b.ok()) throw GeometryProblem(valid_b.error(), inputs);
  const gm::PolygonWithHoles second =
      reflect_b ? gm::ReflectAboutReference(valid_b.value(), {0.0, 0.0}) : valid_b.value();

  auto sum = gm::ConvexMinkowskiSum(valid_a.value(), second);
  if (!sum.ok()) throw GeometryProblem(sum.error(), inputs);

  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  Json polygons = Json::array({EncodePolygon(sum.value())});
  return {{"polygons", std::move(polygons)},
          {"area", gm::Area(sum.value())},
          {"stats",
           {{"elapsed_ms", elapsed_ms},
            {"input_vertices", {CountVertices(a), CountVertices(b)}},
            {"output_vertices", CountVertices(sum.value())}}}};
}

}  // namespace cspace::server::internal
