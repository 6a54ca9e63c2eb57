// POST /v1/minkowski/3d and POST /v1/cspace/3d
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

// Sums of every part of a with every part of b, within one request's overlay
// budget; totals of the statistics in stats.
class PairwiseSums {
 public:
  PairwiseSums(gm::Deadline deadline, std::size_t max_edges)
      : deadline_(deadline), budget_(max_edges) {}

  // The sum's JSON, moved by `offset`; its polytope is appended to keep when
  // keep is given.
  Json Add(const gm::Polytope3& a, const gm::Polytope3& b,
           std::vector<gm::Polytope3>* keep = nullptr, gm::Point3 offset = {0, 0, 0}) {
    gm::Minkowski3Options options;
    options.deadline = deadline_;
    options.max_overlay_edges = budget_;
    auto sum = gm::ConvexMinkowskiSum3(a, b, options);
    if (!sum.ok()) ThrowComputationError(sum.error(), {});
    const gm::Minkowski3Stats& s = sum.value().stats;
    budget_ -= s.overlay_edges;
    totals_.crossings += s.crossings;
    totals_.coincident_nodes += s.coincident_nodes;
    totals_.nodes_on_arcs += s.nodes_on_arcs;
    totals_.overlapping_arcs += s.overlapping_arcs;
    totals_.walk_steps += s.walk_steps;
    totals_.exact_fallbacks += s.exact_fallbacks;
    totals_.overlay_vertices += s.overlay_vertices;
    totals_.overlay_edges += s.overlay_edges;
    totals_.overlay_faces += s.overlay_faces;
    if (!(offset == gm::Point3{0, 0, 0})) {
      for (gm::Point3& v : sum.value().polytope.vertices) {
        v = {v.x + offset.x, v.y + offset.y, v.z + offset.z};
      }
    }
    Json out = EncodePolytope3(sum.value().polytope, sum.value().volume);
    if (keep != nullptr) keep->push_back(std::move(sum.value().polytope));
    return out;
  }

  Json Stats() const {
    return {
        {"crossings", totals_.crossings},         {"coincident_nodes", totals_.coincident_nodes},
        {"nodes_on_arcs", totals_.nodes_on_arcs}, {"overlapping_arcs", totals_.overlapping_arcs},
        {"walk_steps", totals_.walk_steps},       {"exact_fallbacks", totals_.exact_fallbacks},
        {"faces", totals_.overlay_vertices},      {"edges", totals_.overlay_edges},
        {"vertices", totals_.overlay_faces}};
  }

 private:
  gm::Deadline deadline_;
  std::size_t budget_;
  gm::Minkowski3Stats totals_;
};

}  // namespace

Json HandleMinkowski3d(const Json& body, const RequestContext& ctx) {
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
  const std::vector<gm::Polytope3> pa = ValidBody3OrThrow(a);
  std::vector<gm::Polytope3> pb = ValidBody3OrThrow(b);
  if (reflect_b) {
    for (gm::Polytope3& p : pb) p = gm::ReflectAboutReference3(p, {0, 0, 0});
  }
  PairwiseSums sums(deadline, limits.max_overlay_edges_3d);
  Json parts = Json::array();
  for (const gm::Polytope3& x : pa) {
    for (const gm::Polytope3& y : pb) parts.push_back(sums.Add(x, y));
  }
  Json stats = sums.Stats();
  stats["input_vertices"] = {CountVertices3(a), CountVertices3(b)};
  stats["elapsed_ms"] = ElapsedMs(start);
  if (!a.as_parts && !b.as_parts) {
    Json out = std::move(parts[0]);
    out["stats"] = std::move(stats);
    return out;
  }
  return {{"parts", std::move(parts)}, {"stats", std::move(stats)}};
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

// O (+) (r - R) is computed as (O (+) -R) + r: negation is exact, so the
// sum sees the robot's own shape however far the reference is, and the one
// rounding of the translation is bounded by the scale check.
Cspace3dResult ComputeCspace3d(const Cspace3dInput& in, geometry::Deadline deadline,
                               const ApiLimits& limits) {
  std::vector<std::vector<gm::Polytope3>> obstacles;
  std::vector<std::string> pointers;
  for (std::size_t i = 0; i < in.obstacles.size(); ++i) {
    obstacles.push_back(ValidBody3OrThrow(in.obstacles[i]));
    pointers.push_back("/obstacles/" + std::to_string(i));
  }
  std::vector<gm::Polytope3> reflected = ValidBody3OrThrow(in.robot);
  CheckScaleOrThrow(gm::MeasureCspaceScale(obstacles, reflected, in.reference), pointers);
  for (gm::Polytope3& p : reflected) p = gm::ReflectAboutReference3(p, {0, 0, 0});
  PairwiseSums sums(deadline, limits.max_overlay_edges_3d);
  Cspace3dResult out;
  out.encoded = Json::array();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    for (const gm::Polytope3& part : obstacles[i]) {
      for (const gm::Polytope3& r : reflected) {
        Json c = sums.Add(part, r, &out.polytopes, in.reference);
        c["obstacle"] = i;
        out.encoded.push_back(std::move(c));
      }
    }
  }
  out.stats = sums.Stats();
  return out;
}

Json HandleCspace3d(const Json& body, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
  const auto start = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const Cspace3dInput in = DecodeCspace3dInput(reader, limits);
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  reader.Finish();
  Cspace3dResult c = ComputeCspace3d(in, deadline, limits);
  c.stats["elapsed_ms"] = ElapsedMs(start);
  return {{"obstacles", std::move(c.encoded)}, {"stats", std::move(c.stats)}};
}

}  // namespace cspace::server::internal
