// POST /v1/minkowski/2d
#include <algorithm>
#include <numbers>
#include <utility>

#include "cspace/geometry/curve_convolution_2d.h"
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

// a (+) b (b reflected when reflect_b): the exact polygons, or with a curved
// summand the conservative ones.
Json ConvolvedSum(const gm::RoundedShape2& sa, const gm::RoundedShape2& sb, bool reflect_b,
                  double tolerance, bool curves, const gm::MinkowskiOptions& options,
                  const std::vector<std::string>& inputs, const Json& input_vertices,
                  const RequestContext& ctx, std::chrono::steady_clock::time_point start) {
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

// {"method", "measure"?, "tolerance"?} of "convolution": the seed's method
// by name, its estimate (distance when it applies, else the normal
// deviation) and tolerance (distance: 1e-4 of the summands' size; angle: 1
// degree, in radians); at most 2^16 segments (or the server's convolution
// budget, if lower), the deadline the sum's.
gm::CurveConvolutionOptions ReadConvolution(const Json& j, const gm::RoundedShape2& a,
                                            const gm::RoundedShape2& b,
                                            const gm::MinkowskiOptions& sum) {
  if (!j.is_object()) throw SchemaViolation("/convolution", "expected an object");
  // Refused before any sum is computed.
  for (const auto& [s, name] : {std::pair{&a, "/a"}, std::pair{&b, "/b"}}) {
    if (s->radius > 0 && (s->core == gm::RoundedShape2::Core::kPolygon ||
                          s->core == gm::RoundedShape2::Core::kCurved)) {
      throw Problem(422, "unsupported", "Not supported",
                    std::string("the convolution of a rounded polygon is not computed: give ") +
                        name + " as a ring of lines and arcs",
                    {{std::string(name) + "/radius", "a rounded core's boundary is its offset"}});
    }
  }
  ObjectReader reader(j, "/convolution");
  gm::CurveConvolutionOptions o;
  const Json& method = reader.Required("method");
  if (!method.is_string() || !gm::ParseCurveMethod(method.get<std::string>(), &o.method)) {
    throw SchemaViolation("/convolution/method",
                          "expected one of ctc, lsc, bic, hic, qac, lrc, tmc, src");
  }
  o.measure = gm::MeasureApplies(o.method, gm::CurveErrorMeasure::kDistance)
                  ? gm::CurveErrorMeasure::kDistance
                  : gm::CurveErrorMeasure::kNormalDeviation;
  if (const Json* m = reader.Optional("measure")) {
    const std::string name = m->is_string() ? m->get<std::string>() : "";
    if (name != "distance" && name != "normal_deviation") {
      throw SchemaViolation("/convolution/measure", "expected distance or normal_deviation");
    }
    o.measure = name == "distance" ? gm::CurveErrorMeasure::kDistance
                                   : gm::CurveErrorMeasure::kNormalDeviation;
    if (!gm::MeasureApplies(o.method, o.measure)) {
      throw SchemaViolation("/convolution/measure", "the " + name + " estimate does not apply to " +
                                                        method.get<std::string>() +
                                                        " (Lee, Kim & Elber §5.2.1)");
    }
  }
  const gm::Box2 ba = gm::ShapeBox(a), bb = gm::ShapeBox(b);
  const double size = std::max(ba.x1 - ba.x0 + bb.x1 - bb.x0, ba.y1 - ba.y0 + bb.y1 - bb.y0);
  o.tolerance =
      o.measure == gm::CurveErrorMeasure::kDistance ? 1e-4 * size : std::numbers::pi / 180;
  if (const Json* t = reader.Optional("tolerance")) {
    o.tolerance = DecodeNumber(*t, "/convolution/tolerance");
    if (!(o.tolerance > 0)) {
      throw SchemaViolation("/convolution/tolerance", "tolerance must be > 0");
    }
  }
  reader.Finish();
  // The library's default budget (2^16 segments) unless the server's is lower:
  // each segment costs estimates of 64 samples, far more than a polygon's.
  o.max_segments = std::min(o.max_segments, sum.max_convolution_segments);
  o.deadline = sum.deadline;
  return o;
}

// The convolution of a's and b's boundaries approximated as asked: the
// curved part, as B-splines (ApproximateBoundaryConvolution).
Json ConvolutionJson(const gm::RoundedShape2& a, const gm::RoundedShape2& b,
                     const gm::CurveConvolutionOptions& o, const std::vector<std::string>& inputs,
                     RequestTimes* times) {
  gm::CurvedPolygon2 boundaries[2];
  const gm::RoundedShape2* shapes[2] = {&a, &b};
  for (int i = 0; i < 2; ++i) {
    const gm::RoundedShape2& s = *shapes[i];
    const auto t0 = std::chrono::steady_clock::now();
    const gm::Result<gm::RoundedShape2> valid = gm::ValidateShape(s, i);
    if (times) times->validate_ms += ElapsedMs(t0);
    if (!valid.ok()) ThrowComputationError(valid.error(), inputs);
    boundaries[i] = gm::ShapeBoundary(valid.value());
  }
  const gm::Result<gm::CurveConvolution> r =
      gm::ApproximateBoundaryConvolution(boundaries[0], boundaries[1], o);
  if (!r.ok()) {
    // Too fine a tolerance, or too many segments for it: the request's
    // tolerance, not the shapes' coordinates, is what to change.
    const gm::Error& e = r.error();
    if (e.status == gm::Status::kPrecisionExceeded) {
      throw PrecisionProblem("/convolution/tolerance", e.message,
                             "the tolerance is too fine for doubles along the convolution");
    }
    if (e.status == gm::Status::kLimitExceeded) {
      throw Problem(422, "limit-exceeded", "Request exceeds a limit", e.message,
                    {{"/convolution/tolerance", "too many segments at this tolerance"}},
                    gm::LimitName(e.limit));
    }
    ThrowComputationError(e, inputs);
  }
  Json curves = Json::array();
  for (const gm::BSpline2& c : r.value().curves) {
    curves.push_back(EncodeCurvePiece(gm::SplinePiece(c)));
  }
  return {
      {"method", gm::CurveMethodName(o.method)},
      {"measure", o.measure == gm::CurveErrorMeasure::kDistance ? "distance" : "normal_deviation"},
      {"tolerance", o.tolerance},
      {"error", r.value().error},
      {"curves", std::move(curves)},
      {"control_points", r.value().control_points},
      {"segments", r.value().segments},
      {"conservative", false}};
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
  const Json* convolution = reader.Optional("convolution");
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  CheckRequestVertices(CountVertices(sa) + CountVertices(sb), limits);
  const gm::MinkowskiOptions options = SumOptions(ctx, deadline);
  const Json input_vertices = {CountVertices(sa), CountVertices(sb)};
  if (!convolution) {
    return ConvolvedSum(sa, sb, reflect_b, tolerance, curves, options, inputs, input_vertices, ctx,
                        start);
  }
  const gm::RoundedShape2 b = reflect_b ? gm::Negated(sb) : sb;
  const gm::CurveConvolutionOptions convolve = ReadConvolution(*convolution, sa, b, options);
  Json out = ConvolvedSum(sa, sb, reflect_b, tolerance, curves, options, inputs, input_vertices,
                          ctx, start);
  out["convolution"] = ConvolutionJson(sa, b, convolve, inputs, ctx.times);
  out["stats"]["elapsed_ms"] = ElapsedMs(start);
  return out;
}

}  // namespace cspace::server::internal
