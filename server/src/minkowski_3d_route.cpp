// POST /v1/minkowski/3d and POST /v1/cspace/3d
#include "cspace/geometry/cspace_3d.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "cspace/server/json_codec_3d.h"
#include "route_support.h"
#include "routes.h"

namespace cspace::server::internal {
namespace {

namespace gm = cspace::geometry;

}  // namespace

std::size_t CountVertices3(const Body3Input& body) {
  std::size_t n = 0;
  for (const auto& part : body.parts) n += part.polytope.vertices.size();
  return n;
}

namespace {

Json EncodeStats(const gm::Minkowski3Stats& s) {
  return {{"crossings", s.crossings},         {"coincident_nodes", s.coincident_nodes},
          {"nodes_on_arcs", s.nodes_on_arcs}, {"overlapping_arcs", s.overlapping_arcs},
          {"walk_steps", s.walk_steps},       {"exact_fallbacks", s.exact_fallbacks},
          {"faces", s.overlay_vertices},      {"edges", s.overlay_edges},
          {"vertices", s.overlay_faces}};
}

// What encoding a 3D answer holds per edge of its sums besides the sums
// (the document with a node per face index, and its text): 60 to 78 bytes
// measured through the server on crossed prisms of 2 000 and 1 000 sides
// (peak resident memory less the library's 104 bytes per edge).
constexpr std::size_t kAnswerBytesPerEdge3 = 80;

// Asks the request's slot for the answer's memory before it is encoded: a
// 3D sum of two small bodies can have millions of edges. 503 when refused.
void ReserveAnswerMemory3(const RequestContext& ctx, std::size_t edges, gm::Deadline deadline) {
  if (auto refused = gm::TakeMemory(ctx.slot, edges * kAnswerBytesPerEdge3, deadline)) {
    refused->message = "encoding the 3D answer: " + refused->message;
    ThrowComputationError(*refused, {});
  }
}

}  // namespace

Solids3 HandleMinkowski3d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const Body3Input a = DecodeBody3(reader.Required("a"), "/a", limits.max_vertices_per_polygon);
  const Body3Input b = DecodeBody3(reader.Required("b"), "/b", limits.max_vertices_per_polygon);
  bool reflect_b = false;
  if (const Json* r = reader.Optional("reflect_b")) reflect_b = DecodeBool(*r, "/reflect_b");
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  CheckRequestVertices(CountVertices3(a) + CountVertices3(b), limits);
  auto [pa, pb] = ValidBodies3OrThrow(a, b, ctx.times);
  if (reflect_b) {
    for (gm::Polytope3& p : pb) p = gm::ReflectAboutReference3(p, {0, 0, 0});
  }
  auto sums = gm::SumConvexParts3(pa, pb, SumOptions3(ctx, deadline));
  if (!sums.ok()) ThrowComputationError(sums.error(), {});
  ReserveAnswerMemory3(ctx, sums.value().totals.overlay_edges, deadline);
  Json parts = Json::array();
  for (std::size_t k = 0; k < sums.value().sums.size(); ++k) {
    parts.push_back(EncodePolytope3Packed(sums.value().sums[k], sums.value().volumes[k]));
  }
  Json stats = EncodeStats(sums.value().totals);
  stats["input_vertices"] = {CountVertices3(a), CountVertices3(b)};
  stats["elapsed_ms"] = ElapsedMs(start);
  std::vector<gm::Polytope3> polytopes = std::move(sums).value().sums;
  if (!a.as_parts && !b.as_parts) {
    Json out = std::move(parts[0]);
    out["stats"] = std::move(stats);
    return {std::move(out), std::move(polytopes)};
  }
  return {{{"parts", std::move(parts)}, {"stats", std::move(stats)}}, std::move(polytopes)};
}

Cspace3dInput DecodeCspace3dInput(ObjectReader& reader, const ApiLimits& limits) {
  Cspace3dInput in;
  const Json& list = reader.Required("obstacles");
  if (!list.is_array()) throw SchemaViolation("/obstacles", "expected an array of bodies");
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    in.obstacles.push_back(
        DecodeBody3(list[i], "/obstacles/" + std::to_string(i), limits.max_vertices_per_polygon));
    vertices += CountVertices3(in.obstacles.back());
    CheckRequestVertices(vertices, limits);
  }
  in.robot = DecodeBody3(reader.Required("robot"), "/robot", limits.max_vertices_per_polygon);
  CheckRequestVertices(vertices + CountVertices3(in.robot), limits);
  if (const Json* r = reader.Optional("reference")) in.reference = DecodePoint3(*r, "/reference");
  return in;
}

gm::Cspace3 ComputeCspace3d(const Cspace3dInput& in, geometry::Deadline deadline,
                            const RequestContext& ctx) {
  RequestTimes* times = ctx.times;
  std::vector<std::vector<gm::Polytope3>> obstacles;
  std::vector<std::string> pointers;
  for (std::size_t i = 0; i < in.obstacles.size(); ++i) {
    obstacles.push_back(ValidBody3OrThrow(in.obstacles[i], times));
    pointers.push_back("/obstacles/" + std::to_string(i));
  }
  const std::vector<gm::Polytope3> robot = ValidBody3OrThrow(in.robot, times);
  pointers.push_back("/robot");
  pointers.push_back("/reference");
  auto cspace = gm::BuildCspace3(obstacles, robot, in.reference, SumOptions3(ctx, deadline));
  if (!cspace.ok()) ThrowComputationError(cspace.error(), pointers);
  return std::move(cspace).value();
}

Json EncodeCspace3Obstacles(const gm::Cspace3& cspace) {
  Json out = Json::array();
  for (std::size_t k = 0; k < cspace.obstacles.size(); ++k) {
    Json c = EncodePolytope3Packed(cspace.obstacles[k], cspace.volumes[k]);
    c["obstacle"] = cspace.source[k];
    out.push_back(std::move(c));
  }
  return out;
}

Solids3 HandleCspace3d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const Cspace3dInput in = DecodeCspace3dInput(reader, limits);
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  gm::Cspace3 c = ComputeCspace3d(in, deadline, ctx);
  ReserveAnswerMemory3(ctx, c.totals.overlay_edges, deadline);
  Json stats = EncodeStats(c.totals);
  stats["elapsed_ms"] = ElapsedMs(start);
  Json document = {{"obstacles", EncodeCspace3Obstacles(c)}, {"stats", std::move(stats)}};
  return {std::move(document), std::move(c.obstacles)};
}

}  // namespace cspace::server::internal
