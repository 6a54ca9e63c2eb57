// POST /v1/minkowski/2d
#include "cspace/geometry/measure_2d.h"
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

// a (+) b with a curved summand: the C-space of the robot -b (b when
// reflect_b) at the origin among {a}, conservative within the tolerance.
Json CurvedMinkowski2d(const gm::RoundedShape2& a, const gm::RoundedShape2& b, bool reflect_b,
                       double tolerance, bool curves, const gm::MinkowskiOptions& options,
                       const std::vector<std::string>& pointers, Json input_vertices,
                       const RequestContext& ctx, std::chrono::steady_clock::time_point start) {
  const gm::Cspace2 sum = ComputeCspace2d({a}, reflect_b ? b : gm::Negated(b), {0.0, 0.0},
                                          tolerance, options, pointers, ctx.times);
  Json out = {{"polygons", EncodePolygonSetPacked(sum.obstacles)},
              {"area", gm::Area(sum.obstacles)},
              {"stats",
               {{"convolution_segments", sum.totals.convolution_segments},
                {"intersections", sum.totals.intersections},
                {"faces", sum.totals.faces},
                {"input_vertices", std::move(input_vertices)},
                {"elapsed_ms", ElapsedMs(start)}}},
              {"curved", CurvedJson(sum)}};
  if (curves) out["curves"] = CurvesJson(gm::CurvedObstacles(sum, options));
  return out;
}

Json HandleMinkowski2d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  std::vector<std::string> inputs(2);
  const gm::RoundedShape2 sa =
      DecodeShape2(reader.Required("a"), "/a", limits.max_vertices_per_polygon, &inputs[0]);
  const gm::RoundedShape2 sb =
      DecodeShape2(reader.Required("b"), "/b", limits.max_vertices_per_polygon, &inputs[1]);
  bool reflect_b = false;
  if (const Json* r = reader.Optional("reflect_b")) reflect_b = DecodeBool(*r, "/reflect_b");
  const double tolerance = ReadTolerance(reader);
  const bool curves = ReadCurves(reader);
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  CheckRequestVertices(CountVertices(sa) + CountVertices(sb), limits);
  const gm::MinkowskiOptions options = SumOptions(limits, deadline);
  const Json input_vertices = {CountVertices(sa), CountVertices(sb)};
  if (sa.curved() || sb.curved()) {
    // a (+) b = b (+) a: a disk or rounded polygon b makes the sum an offset
    // of a's core (the C-space of a disk robot), whose exact arcs `curves`
    // can give; a curved a with a polygon b is summed the other way round.
    if (!sb.curved() && sa.core != gm::RoundedShape2::Core::kCurved) {
      return CurvedMinkowski2d(reflect_b ? gm::Negated(sb) : sb, sa, false, tolerance, curves,
                               options, {inputs[1], inputs[0], "/reflect_b"}, input_vertices, ctx,
                               start);
    }
    return CurvedMinkowski2d(sa, sb, reflect_b, tolerance, curves, options,
                             {inputs[0], inputs[1], "/reflect_b"}, input_vertices, ctx, start);
  }

  const gm::PolygonWithHoles& a = sa.polygon;
  const gm::PolygonWithHoles& b = sb.polygon;
  const gm::PolygonWithHoles va = ValidOrThrow(a, 0, inputs, ctx.times);
  gm::PolygonWithHoles vb = ValidOrThrow(b, 1, inputs, ctx.times);
  if (reflect_b) vb = gm::ReflectAboutReference(vb, {0.0, 0.0});

  auto sum = gm::MinkowskiSum(va, vb, options);
  if (!sum.ok()) ThrowComputationError(sum.error(), inputs);

  Json stats = EncodeSumStats(sum.value().stats);
  stats["input_vertices"] = input_vertices;
  stats["elapsed_ms"] = ElapsedMs(start);
  Json out = {{"polygons", EncodePolygonSetPacked(sum.value().polygons)},
              {"area", sum.value().area},
              {"stats", std::move(stats)}};
  // Exact polygons: their edges, bound 0.
  if (curves) out["curves"] = CurvesJson(gm::OffsetBoundaryPieces({}, sum.value().polygons, 0, 0));
  return out;
}

}  // namespace cspace::server::internal
