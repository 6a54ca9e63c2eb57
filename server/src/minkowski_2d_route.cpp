// POST /v1/minkowski/2d
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/transform_2d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {

namespace gm = cspace::geometry;

Json EncodeSumStats(const gm::MinkowskiStats& s) {
  return {{"convolution_segments", s.convolution_segments},
          {"full_convolution_segments", s.full_convolution_segments},
          {"intersections", s.intersections},
          {"vertices", s.vertices},
          {"edges", s.edges},
          {"faces", s.faces},
          {"exact_face_tests", s.exact_face_tests},
          {"filled_holes", s.filled_holes},
          {"convex_path", s.convex_path}};
}

Json HandleMinkowski2d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const gm::PolygonWithHoles a =
      DecodePolygon(reader.Required("a"), "/a", limits.max_vertices_per_polygon);
  const gm::PolygonWithHoles b =
      DecodePolygon(reader.Required("b"), "/b", limits.max_vertices_per_polygon);
  bool reflect_b = false;
  if (const Json* r = reader.Optional("reflect_b")) reflect_b = DecodeBool(*r, "/reflect_b");
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  CheckRequestVertices(CountVertices(a) + CountVertices(b), limits);

  const std::vector<std::string> inputs = {"/a", "/b"};
  const gm::PolygonWithHoles va = ValidOrThrow(a, 0, inputs, ctx.times);
  gm::PolygonWithHoles vb = ValidOrThrow(b, 1, inputs, ctx.times);
  if (reflect_b) vb = gm::ReflectAboutReference(vb, {0.0, 0.0});

  const gm::MinkowskiOptions options = SumOptions(limits, deadline);
  auto sum = gm::MinkowskiSum(va, vb, options);
  if (!sum.ok()) ThrowComputationError(sum.error(), inputs);

  Json stats = EncodeSumStats(sum.value().stats);
  stats["input_vertices"] = {CountVertices(a), CountVertices(b)};
  stats["elapsed_ms"] = ElapsedMs(start);
  return {{"polygons", EncodePolygonSetPacked(sum.value().polygons)},
          {"area", sum.value().area},
          {"stats", std::move(stats)}};
}

}  // namespace cspace::server::internal
