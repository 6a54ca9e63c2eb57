// POST /v1/cspace/2d: the union of obstacle (+) (reference - robot).
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {

namespace gm = cspace::geometry;

std::vector<gm::RoundedShape2> DecodeObstacles(const Json& list, const ApiLimits& limits,
                                               std::vector<std::string>& pointers,
                                               std::size_t& vertices) {
  if (!list.is_array()) throw SchemaViolation("/obstacles", "expected an array of polygons");
  std::vector<gm::RoundedShape2> obstacles;
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::string core;
    obstacles.push_back(DecodeShape2(list[i], "/obstacles/" + std::to_string(i),
                                     limits.max_vertices_per_polygon, &core));
    pointers.push_back(std::move(core));
    vertices += CountVertices(obstacles.back());
    CheckRequestVertices(vertices, limits);
  }
  return obstacles;
}

double ReadTolerance(ObjectReader& reader) {
  const Json* t = reader.Optional("tolerance");
  if (t == nullptr) return 0;
  const double tolerance = DecodeNumber(*t, "/tolerance");
  if (!(tolerance > 0)) throw SchemaViolation("/tolerance", "tolerance must be > 0");
  return tolerance;
}

gm::Cspace2 ComputeCspace2d(const std::vector<gm::RoundedShape2>& obstacles,
                            const gm::RoundedShape2& robot, gm::Point2 reference, double tolerance,
                            const gm::MinkowskiOptions& options, std::vector<std::string> pointers,
                            RequestTimes* times) {
  pointers.push_back("/reference");  // input n + 1 of BuildCspace2
  if (tolerance <= 0) tolerance = gm::DefaultCurveTolerance(obstacles, robot);
  auto cspace = gm::BuildCurvedCspace2(obstacles, robot, reference, tolerance, options);
  if (!cspace.ok()) ThrowComputationError(cspace.error(), pointers);
  if (times) times->validate_ms += cspace.value().validate_ms;
  return std::move(cspace).value();
}

Json CurvedJson(const gm::Cspace2& cspace) {
  return {
      {"conservative", true}, {"tolerance", cspace.curve_tolerance}, {"bound", cspace.curve_bound}};
}

bool ReadCurves(ObjectReader& reader) {
  const Json* c = reader.Optional("curves");
  return c != nullptr && DecodeBool(*c, "/curves");
}

Json CurvesJson(const gm::OffsetPieces& pieces) {
  Json polygons = Json::array();
  for (const gm::CurvedPolygon2& p : pieces.polygons) polygons.push_back(EncodeCurvedPolygon(p));
  return {{"polygons", std::move(polygons)},
          {"bound", pieces.bound},
          {"arcs", pieces.arcs},
          {"lines", pieces.lines},
          {"line_rings", pieces.line_rings},
          {"wide_rings", pieces.wide_rings}};
}

Json HandleCspace2d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  std::vector<std::string> pointers;
  std::size_t vertices = 0;
  const std::vector<gm::RoundedShape2> obstacles =
      DecodeObstacles(reader.Required("obstacles"), limits, pointers, vertices);
  std::string robot_pointer;
  const gm::RoundedShape2 robot = DecodeShape2(reader.Required("robot"), "/robot",
                                               limits.max_vertices_per_polygon, &robot_pointer);
  gm::Point2 reference{0.0, 0.0};
  if (const Json* r = reader.Optional("reference")) reference = DecodePoint2(*r, "/reference");
  const double tolerance = ReadTolerance(reader);
  const bool curves = ReadCurves(reader);
  const gm::MinkowskiOptions options = SumOptions(ctx, ReadDeadline(reader, ctx));
  reader.Finish();
  CheckRequestVertices(vertices + CountVertices(robot), limits);
  pointers.push_back(robot_pointer);
  const gm::Cspace2 cspace =
      ComputeCspace2d(obstacles, robot, reference, tolerance, options, pointers, ctx.times);

  Json out = {{"obstacles", EncodePolygonSetPacked(cspace.obstacles)},
              {"area", gm::Area(cspace.obstacles)},
              {"stats",
               {{"obstacles", obstacles.size()},
                {"components", cspace.obstacles.size()},
                {"convolution_segments", cspace.totals.convolution_segments},
                {"intersections", cspace.totals.intersections},
                {"faces", cspace.totals.faces},
                {"elapsed_ms", ElapsedMs(start)}}}};
  if (cspace.curved) out["curved"] = CurvedJson(cspace);
  if (curves) out["curves"] = CurvesJson(gm::CurvedObstacles(cspace, options));
  return out;
}

}  // namespace cspace::server::internal
