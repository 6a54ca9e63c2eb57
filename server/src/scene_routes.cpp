// /metrics and /v1/scenes...: stored scenes, their cached C-space, planning
// and point queries on them.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "admission.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/planner/point_query_2d.h"
#include "cspace/planner/point_query_3d.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/metrics.h"
#include "cspace/server/scene_store.h"
#include "json_document.h"
#include "render_svg.h"
#include "route_support.h"
#include "routes.h"
#include "web_page.h"

namespace cspace::server::internal {
namespace {

namespace gm = cspace::geometry;
namespace pl = cspace::planner;

// A grid scene stores {"grid": {"frame", "obstacle"}} where the others store
// their list of obstacles.
bool IsGridScene(const Scene& s) { return !s.obstacles.empty() && s.obstacles[0] == '{'; }

Json SceneJson(const Scene& s, bool with_obstacles) {
  Json j = {{"id", s.id},           {"name", s.name},       {"dimension", s.dimension},
            {"version", s.version}, {"created", s.created}, {"updated", s.updated}};
  if (with_obstacles) {
    Json stored = Json::parse(s.obstacles);
    if (IsGridScene(s)) {
      j["grid"] = std::move(stored["grid"]);
    } else {
      j["obstacles"] = std::move(stored);
    }
  }
  return j;
}

// 422 unsupported for a grid scene: `what` needs polygons or polytopes.
void RefuseGridScene(const Scene& s, const std::string& what) {
  if (!IsGridScene(s)) return;
  throw Problem(422, "unsupported", "Not supported",
                what + " needs a scene of shapes or bodies; scene " + s.id + " is a grid");
}

// A grid scene's obstacle cells (validated when stored).
gm::BitGrid SceneObstacleGrid(const Scene& s, const RequestContext& ctx,
                              const gm::Deadline& deadline) {
  const Json stored = ParseDocument(s.obstacles);
  ObjectReader reader(stored.at("grid"), "/grid");
  gm::BitGrid g = ReadObstacleGrid(reader, "/grid", ctx, deadline);
  reader.Finish();
  return g;
}

struct SceneBody {
  std::string name;
  int dimension = 2;
  std::string obstacles;                // the JSON text
  std::optional<std::int64_t> version;  // a replace's: the version it replaces
};

// Validates a scene body. A replace may name the version it replaces (the
// "version" of the scene it read), as If-Match does.
SceneBody ReadSceneBody(const Json& body, const RequestContext& ctx, bool replace = false) {
  const ApiLimits& limits = ctx.limits;
  ObjectReader reader(body, "");
  std::optional<std::int64_t> version;
  if (const Json* v = replace ? reader.Optional("version") : nullptr) {
    if (!v->is_number_integer() || v->get<std::int64_t>() < 1) {
      throw SchemaViolation("/version", "version must be a positive integer (the scene's version)");
    }
    version = v->get<std::int64_t>();
  }
  const Json& name = reader.Required("name");
  if (!name.is_string() || name.get<std::string>().empty() ||
      name.get<std::string>().size() > 200) {
    throw SchemaViolation("/name", "name must be a string of 1 to 200 characters");
  }
  const Json& dim = reader.Required("dimension");
  if (!dim.is_number_integer() || (dim.get<int>() != 2 && dim.get<int>() != 3)) {
    throw SchemaViolation("/dimension", "dimension must be 2 or 3");
  }
  const Json* grid = reader.Optional("grid");
  const Json* listed = grid ? reader.Optional("obstacles") : &reader.Required("obstacles");
  reader.Finish();
  if (grid != nullptr) {
    if (listed != nullptr) {
      throw SchemaViolation("/grid", "a scene holds obstacles or a grid, not both");
    }
    ObjectReader grid_reader(*grid, "/grid");
    const gm::BitGrid cells = ReadObstacleGrid(
        grid_reader, "/grid", ctx,
        gm::Deadline::In(std::chrono::milliseconds(static_cast<long>(limits.default_timeout_ms))));
    grid_reader.Finish();
    if (cells.frame().Dimension() != dim.get<int>()) {
      throw SchemaViolation("/grid", "the grid's frame is " +
                                         std::to_string(cells.frame().Dimension()) +
                                         "D; dimension says " + std::to_string(dim.get<int>()));
    }
    Json stored = Json::object();
    stored["grid"] = *grid;
    return {name.get<std::string>(), dim.get<int>(), DumpDocument(stored), version};
  }
  const Json& obstacles = *listed;
  if (dim.get<int>() == 2) {
    std::vector<std::string> pointers;
    std::size_t vertices = 0;
    const auto shapes = DecodeObstacles(obstacles, limits, pointers, vertices);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (shapes[i].curved()) {
        const auto valid = gm::ValidateShape(shapes[i], int(i));
        if (!valid.ok()) throw GeometryProblem(valid.error(), pointers);
      } else {
        ValidOrThrow(shapes[i].polygon, int(i), pointers, ctx.times);
      }
    }
  } else {
    if (!obstacles.is_array()) throw SchemaViolation("/obstacles", "expected an array of bodies");
    std::size_t vertices = 0;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const Body3Input b = DecodeBody3(obstacles[i], "/obstacles/" + std::to_string(i),
                                       limits.max_vertices_per_polygon);
      vertices += CountVertices3(b);
      CheckRequestVertices(vertices, limits);
      ValidBody3OrThrow(b, ctx.times);
    }
  }
  return {name.get<std::string>(), dim.get<int>(), DumpDocument(obstacles), version};
}

// A scene's version as its entity tag (RFC 9110 8.8.3): strong and quoted.
std::string EntityTag(std::int64_t version) { return '"' + std::to_string(version) + '"'; }

// What a write must find, from If-Match and a replace body's "version": no
// condition, any scene ("*"), or one version. A tag that is no version of
// ours (a weak one, or another server's) can never match: version 0.
struct WriteCondition {
  bool given = false;      // If-Match was sent
  bool from_body = false;  // the version came from the body (409, not 412)
  std::optional<std::int64_t> version;
};

WriteCondition ReadWriteCondition(const RequestContext& ctx,
                                  std::optional<std::int64_t> body_version) {
  WriteCondition c;
  const std::vector<std::string_view> tags = HeaderItems(ctx.request.if_match);
  if (tags.size() > 1) {
    throw Problem(400, "bad-header", "Bad header",
                  "If-Match names one entity tag (the scene's ETag) or *; got " +
                      std::to_string(tags.size()));
  }
  if (tags.size() == 1) {
    c.given = true;
    const std::string_view t = tags[0];
    if (t != "*") {
      // Our tags are versions without leading zeros, compared byte for byte.
      const bool quoted = t.size() >= 3 && t.size() < 20 && t.front() == '"' && t.back() == '"' &&
                          t[1] != '0' && t.find_first_not_of("0123456789", 1) == t.size() - 1;
      c.version = quoted ? std::stoll(std::string(t.substr(1, t.size() - 2))) : 0;
    }
  }
  if (body_version) {
    if (c.version && *c.version != *body_version) {
      throw Problem(400, "bad-header", "Bad header",
                    "If-Match names " + ctx.request.if_match + " but the body's version is " +
                        std::to_string(*body_version));
    }
    if (!c.version) c.from_body = true;
    c.version = body_version;
  }
  return c;
}

// The answer to a write its condition refused: 412 for If-Match (RFC 9110
// 13.1.1), 409 for a stale "version" in the body; the scene's ETag beside.
ApiResponse RefusedWrite(const std::string& id, const WriteCondition& c, const WriteResult& r) {
  const bool gone = r.outcome == StoreWrite::kNoScene;
  const int status = c.from_body && !gone ? 409 : 412;
  const std::string detail = gone ? "no scene " + id + " (If-Match needs one)"
                                  : "scene " + id + " is at version " +
                                        std::to_string(r.current_version) + ", not " +
                                        std::to_string(c.version.value_or(0)) +
                                        ": another write came first; read it again and retry";
  const Problem p(status, status == 409 ? "version-conflict" : "precondition-failed",
                  status == 409 ? "Version conflict" : "Precondition failed", detail, {},
                  gone ? "no_scene" : "stale_version");
  ApiResponse out{status, "application/problem+json", p.Body(), {}};
  if (!gone) out.headers.push_back({"ETag", EntityTag(r.current_version)});
  return out;
}

// Logged as well: an operator needs to see a failing disk.
Problem StorageProblem(const std::string& what, const std::string& error) {
  std::fprintf(stderr, "cspace-server: storage: %s: %s\n", what.c_str(), error.c_str());
  return Problem(503, "storage", "Storage failure", what + ": " + error, {}, "storage");
}

Problem StorageProblem(const std::string& error) {
  return StorageProblem("the scene could not be stored", error);
}

// The answer to a replace or delete that did not happen; nothing when it
// did. A store failure is a 503 (what: what could not be done), a refused
// condition 412 or 409, a missing scene 404.
std::optional<ApiResponse> NotWritten(const std::string& id, const WriteCondition& c,
                                      const WriteResult& r, const std::string& what) {
  if (r.outcome == StoreWrite::kFailed) throw StorageProblem(what, r.error);
  if (r.outcome == StoreWrite::kStale || (r.outcome == StoreWrite::kNoScene && c.given))
    return RefusedWrite(id, c, r);
  if (r.outcome == StoreWrite::kNoScene)
    throw Problem(404, "scene-not-found", "Scene not found", "no scene " + id);
  return std::nullopt;
}

Scene LoadScene(const Service& service, const std::string& id) {
  std::string error;
  std::optional<Scene> s = service.store->Get(id, &error);
  if (!error.empty()) throw StorageProblem("the scene could not be read", error);
  if (!s) throw Problem(404, "scene-not-found", "Scene not found", "no scene " + id);
  return *std::move(s);
}

// The cache key of the scene's C-space (prefix "": translation; "se2\nK":
// K orientation layers) for a robot, reference and tolerance (0: the
// default), as their canonical JSON text.
std::string RobotKey(const Scene& scene, const std::string& prefix, const Json& robot,
                     const Json* reference, double tolerance) {
  return CspaceCache::Key(
      scene.id, scene.version,
      prefix + DumpDocument(robot) + '\n' + (reference ? reference->dump() : "-") +
          (tolerance > 0 ? '\n' + DumpDocument(Json(tolerance)) : std::string()));
}

// The scene's C-space for (robot, reference), from the cache or computed and
// cached. Reads "robot" and "reference" from the reader.
std::shared_ptr<const CachedCspace> SceneCspace(const RequestContext& ctx, const Scene& scene,
                                                ObjectReader& reader, const gm::Deadline& deadline,
                                                bool* hit) {
  RefuseGridScene(scene, "this request");
  const Service& service = ctx.service;
  const ApiLimits& limits = ctx.limits;
  const Json& robot = reader.Required("robot");
  const Json* reference = reader.Optional("reference");
  const double tolerance = ReadTolerance(reader);
  const std::string key = RobotKey(scene, "", robot, reference, tolerance);
  if (service.cache) {
    if (auto cached = service.cache->Get(key)) {
      *hit = true;
      return cached;
    }
  }
  *hit = false;
  std::shared_ptr<const CachedCspace> c;
  const Json obstacles = ParseDocument(scene.obstacles);
  if (scene.dimension == 2) {
    std::vector<std::string> pointers;
    std::size_t vertices = 0;
    const auto shapes = DecodeObstacles(obstacles, limits, pointers, vertices);
    std::string robot_pointer;
    const gm::RoundedShape2 r =
        DecodeShape2(robot, "/robot", limits.max_vertices_per_polygon, &robot_pointer);
    gm::Point2 ref{0, 0};
    if (reference) ref = DecodePoint2(*reference, "/reference");
    pointers.push_back(robot_pointer);
    const gm::MinkowskiOptions options = SumOptions(ctx, deadline);
    c = std::make_shared<CachedCspace>(
        ComputeCspace2d(shapes, r, ref, tolerance, options, pointers, ctx.times));
  } else {
    Cspace3dInput in;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      in.obstacles.push_back(DecodeBody3(obstacles[i], "/obstacles/" + std::to_string(i),
                                         limits.max_vertices_per_polygon));
    }
    in.robot = DecodeBody3(robot, "/robot", limits.max_vertices_per_polygon);
    if (reference) in.reference = DecodePoint3(*reference, "/reference");
    c = std::make_shared<CachedCspace>(ComputeCspace3d(in, deadline, ctx));
  }
  if (service.cache) service.cache->Put(key, c);
  return c;
}

// A grid scene's C-space grid for the body's "robot" and "outside", from
// the cache or computed and cached (a dilation: up to hundreds of ms).
std::shared_ptr<const CachedCspace> SceneGridCspace(const RequestContext& ctx, const Scene& scene,
                                                    ObjectReader& reader,
                                                    const gm::Deadline& deadline, bool* hit) {
  const std::string key =
      RobotKey(scene, "grid\n", reader.Required("robot"), reader.Optional("outside"), 0);
  if (ctx.service.cache) {
    if (auto cached = ctx.service.cache->Get(key)) {
      *hit = true;
      return cached;
    }
  }
  *hit = false;
  auto c = std::make_shared<CachedCspace>(
      CspaceOfGrid(SceneObstacleGrid(scene, ctx, deadline), reader, "", ctx, deadline));
  if (ctx.service.cache) ctx.service.cache->Put(key, c);
  return c;
}

Json CacheStats(bool hit, const Scene& scene) {
  return {{"cache", hit ? "hit" : "miss"}, {"scene_version", scene.version}};
}

ApiResponse PostCspace(const RequestContext& ctx, const Scene& scene, const Json& body) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  if (IsGridScene(scene)) {
    // The scene's cells for the body's robot and outside (/v1/cspace/grid's answer).
    const bool rows = ReadGridEncoding(reader);
    bool grid_hit = false;
    const auto c = SceneGridCspace(ctx, scene, reader, deadline, &grid_hit);
    reader.Finish();
    Json out = GridCspaceDocument(c->grid(), rows, t0);
    out["stats"].update(CacheStats(grid_hit, scene));
    return DocumentResponse(ctx, 200, out);
  }
  bool hit = false;
  const bool curves = ReadCurves(reader);
  if (curves && scene.dimension == 3) throw SchemaViolation("/curves", "curves are for 2D scenes");
  const auto c = SceneCspace(ctx, scene, reader, deadline, &hit);
  reader.Finish();
  Json stats = CacheStats(hit, scene);
  if (c->dimension() == 3) {
    stats["elapsed_ms"] = ElapsedMs(t0);
    return DocumentResponse(
        ctx, 200,
        {{"obstacles", EncodeCspace3Obstacles(c->cspace3())}, {"stats", std::move(stats)}});
  }
  Json out = {{"obstacles", EncodePolygonSetPacked(c->cspace2().obstacles)},
              {"area", gm::Area(c->cspace2().obstacles)},
              {"stats", std::move(stats)}};
  if (c->cspace2().curved) out["curved"] = CurvedJson(c->cspace2());
  if (curves) {
    out["curves"] = CurvesJson(gm::CurvedObstacles(c->cspace2(), SumOptions(ctx, deadline)));
  }
  out["stats"]["elapsed_ms"] = ElapsedMs(t0);
  return DocumentResponse(ctx, 200, out);
}

ApiResponse PostPlan(const RequestContext& ctx, const Scene& scene, const Json& body) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  bool hit = false;
  Json out;
  if (IsGridScene(scene)) {
    const GridPlanQuery q = ReadGridPlanQuery(reader, ctx, scene.dimension);
    const auto c = SceneGridCspace(ctx, scene, reader, q.deadline, &hit);
    reader.Finish();
    const pl::ShortestPaths2d* paths = nullptr;
    if (q.search == pl::Search::kExact && c->dimension() == 2) {
      // The polygons may be built now.
      CheckBlockedPolygons(c->GridPolygonVertices(), c->grid().cells.frame().Cells(), ctx,
                           "/grid/frame", "search exact");
      paths = &c->Paths2();
    }
    out = RunGridPlan(c->grid(), &c->GridVoxels(), q, ctx, "/grid/frame", t0, paths);
    out["stats"].update(CacheStats(hit, scene));
    return DocumentResponse(ctx, 200, out);
  }
  if (scene.dimension == 2) {
    const Plan2dQuery q = ReadPlan2dQuery(reader, ctx);
    const auto c = SceneCspace(ctx, scene, reader, q.deadline, &hit);
    reader.Finish();
    out = RunPlan2d(c->Paths2(), q, t0);
    if (c->cspace2().curved) out["curved"] = CurvedJson(c->cspace2());
  } else {
    const Plan3dQuery q = ReadPlan3dQuery(reader, ctx);
    const auto c = SceneCspace(ctx, scene, reader, q.deadline, &hit);
    reader.Finish();
    out = RunPlan3d(c->Contacts(), q, t0);
  }
  out["stats"].update(CacheStats(hit, scene));
  return DocumentResponse(ctx, 200, out);
}

// A point query asks for at most the service's max_query_points.
void CheckQueryPoints(std::size_t count, const Service& service) {
  if (count > service.max_query_points) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the request has " + std::to_string(count) + " points; the limit is " +
                      std::to_string(service.max_query_points),
                  {{"/points", "too many points"}}, "too_many_points");
  }
}

// The scene's C-space for the reader's robot and reference (its deadline
// the reader's timeout_ms), and for each point (points2 in a 2D scene,
// points3 in 3D) whether it is inside a C-obstacle and its distance.
void QueryScene(const RequestContext& ctx, const Scene& scene, ObjectReader& reader,
                const std::vector<gm::Point2>& points2, const std::vector<gm::Point3>& points3,
                bool* hit, std::vector<char>& inside, std::vector<double>& distance) {
  const gm::Deadline deadline = ReadDeadline(reader, ctx);
  const auto c = SceneCspace(ctx, scene, reader, deadline, hit);
  reader.Finish();
  if (scene.dimension == 2) {
    c->Clearance2().Query(points2, inside, distance, 2);
  } else {
    c->Clearance3().Query(points3, inside, distance, 2);
  }
}

ApiResponse PostQuery(const RequestContext& ctx, const Scene& scene, const Json& body) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectReader reader(body, "");
  const Json& points_json = reader.Required("points");
  if (!IsList(points_json)) throw SchemaViolation("/points", "expected an array of points");
  CheckQueryPoints(ListSize(points_json), ctx.service);
  std::vector<gm::Point2> points2;
  std::vector<gm::Point3> points3;
  if (scene.dimension == 2) {
    points2 = DecodePoints2(points_json, "/points");
  } else {
    points3 = DecodePoints3(points_json, "/points");
  }
  bool hit = false;
  std::vector<char> inside;
  std::vector<double> distance;
  QueryScene(ctx, scene, reader, points2, points3, &hit, inside, distance);
  Json in = Json::array(), dist = Json::array();
  for (std::size_t i = 0; i < inside.size(); ++i) {
    in.push_back(bool(inside[i]));
    // No C-obstacle at all: the distance is unbounded; JSON has no infinity.
    dist.push_back(std::isfinite(distance[i]) ? Json(distance[i]) : Json(nullptr));
  }
  Json stats = CacheStats(hit, scene);
  stats["points"] = inside.size();
  stats["elapsed_ms"] = ElapsedMs(t0);
  return DocumentResponse(
      ctx, 200, {{"inside", std::move(in)}, {"distance", std::move(dist)}, {"stats", stats}});
}

// The robot turned by theta about its reference and moved so that the
// reference is at p (for drawing; rounded once more).
gm::RoundedShape2 PlacedShape(const gm::RoundedShape2& robot, gm::Point2 reference, gm::Point2 p,
                              double theta) {
  return gm::Translated(gm::TurnAbout(robot, reference, theta).shape, p - reference);
}

// GET /v1/scenes/{id}/render.svg?robot=JSON&reference=JSON&path=JSON: the
// obstacles, the C-obstacles of the robot when one is given, the path.
ApiResponse RenderScene(const RequestContext& ctx, const Scene& scene) {
  const ApiLimits& limits = ctx.limits;
  const ApiRequest& request = ctx.request;
  if (scene.dimension != 2) {
    throw Problem(422, "unsupported", "Not supported", "pictures are available for 2D scenes only");
  }
  RefuseGridScene(scene, "render.svg");
  auto param = [&](const char* key) -> std::optional<Json> {
    const auto it = request.query.find(key);
    if (it == request.query.end()) return std::nullopt;
    Json j = Json::parse(it->second, nullptr, false);
    if (j.is_discarded()) {
      throw Problem(400, "bad-query", "Bad query parameter",
                    std::string(key) + " must be URL-encoded JSON");
    }
    return j;
  };
  std::vector<std::string> pointers;
  std::size_t vertices = 0;
  const auto obstacles =
      DecodeObstacles(ParseDocument(scene.obstacles), limits, pointers, vertices);
  // A path of poses [x, y, theta] is a turning robot's: the robot is drawn
  // along it (up to 60 poses spread over it, and its end) instead of the
  // C-obstacles of one heading. The first point says which: all are poses,
  // or all are points.
  std::vector<gm::Point2> path;
  std::vector<double> headings;
  if (auto p = param("path")) {
    if (!p->is_array()) throw SchemaViolation("?path", "path must be an array of points");
    const bool poses = !p->empty() && (*p)[0].is_array() && (*p)[0].size() == 3;
    for (std::size_t i = 0; i < p->size(); ++i) {
      const std::string pointer = "?path/" + std::to_string(i);
      if (!poses) {
        path.push_back(DecodePoint2((*p)[i], pointer));
        continue;
      }
      const pl::Pose2 pose = DecodePose((*p)[i], pointer);
      path.push_back(pose.p);
      headings.push_back(pose.theta);
    }
  }
  // The C-obstacles of one heading, with their exact arcs where they have them.
  std::optional<std::vector<gm::CurvedPolygon2>> c_obstacles;
  std::vector<gm::RoundedShape2> footprints;
  if (auto robot = param("robot")) {
    Json body = {{"robot", *robot}};
    if (auto ref = param("reference")) body["reference"] = *ref;
    ObjectReader reader(body, "");
    if (!headings.empty()) {
      Se2Input in;
      ReadSe2Robot(reader, limits, in);
      const std::size_t step = std::max<std::size_t>(1, (path.size() + 59) / 60);
      for (std::size_t i = 0; i < path.size(); ++i) {
        if (i % step != 0 && i + 1 != path.size()) continue;
        footprints.push_back(PlacedShape(in.robot, in.reference, path[i], headings[i]));
      }
    } else {
      bool hit = false;
      const gm::Deadline deadline = ReadDeadline(reader, ctx);
      const auto cspace = SceneCspace(ctx, scene, reader, deadline, &hit);
      c_obstacles = gm::CurvedObstaclesAsBuilt(cspace->cspace2()).polygons;
    }
  }
  ApiResponse r{200,
                "image/svg+xml",
                RenderSvg(obstacles, c_obstacles ? &*c_obstacles : nullptr, path, footprints),
                {}};
  return r;
}

// The query string of a raw points query, as the document a JSON query
// would have: "robot" and "reference" are JSON text (the same values),
// "timeout_ms" a number; the shape "N,D" (N points of the scene's D
// coordinates) is returned. Any other parameter is refused by name.
Json RawQueryDocument(const RequestContext& ctx, int dimension, std::size_t* count) {
  Json doc = Json::object();
  bool shaped = false;
  for (const auto& [key, value] : ctx.request.query) {
    if (key == "shape") {
      std::size_t n = 0, d = 0;
      const char* end = value.data() + value.size();
      auto r = std::from_chars(value.data(), end, n);
      if (r.ec == std::errc() && r.ptr != end && *r.ptr == ',') {
        r = std::from_chars(r.ptr + 1, end, d);
      }
      if (r.ec != std::errc() || r.ptr != end || d != static_cast<std::size_t>(dimension)) {
        throw Problem(400, "bad-query", "Bad query parameter",
                      "shape must be N," + std::to_string(dimension) + " (N points of the " +
                          std::to_string(dimension) + "D scene's coordinates), got \"" + value +
                          "\"");
      }
      *count = n;
      shaped = true;
    } else if (key == "robot" || key == "reference") {
      try {
        doc[key] = ParseBody(value, ctx.limits, BodyFormat::kJson);  // as a body's, depth and all
      } catch (const Problem& p) {
        throw Problem(400, "bad-query", "Bad query parameter",
                      key + " must be JSON text (URL-encoded): " + p.detail());
      }
    } else if (key == "timeout_ms") {
      double ms = 0;
      const auto r = std::from_chars(value.data(), value.data() + value.size(), ms);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size()) {
        throw Problem(400, "bad-query", "Bad query parameter",
                      "timeout_ms must be a number, got \"" + value + "\"");
      }
      doc[key] = ms;
    } else {
      throw Problem(400, "bad-query", "Bad query parameter",
                    "unknown parameter " + key +
                        " for raw points (shape, robot, reference and timeout_ms are known)");
    }
  }
  if (!shaped) {
    throw Problem(400, "bad-query", "Bad query parameter",
                  "shape=N," + std::to_string(dimension) +
                      " is required with an application/octet-stream body");
  }
  return doc;
}

// The body's count points of P's doubles (precondition: the body holds
// count x sizeof(P) bytes), each coordinate finite, else a 422 naming
// /points/i/k and its bytes.
template <class P>
std::vector<P> RawPoints(const std::string& body, std::size_t count) {
  constexpr std::size_t kD = sizeof(P) / sizeof(double);
  std::vector<P> points(count);
  if (count > 0) std::memcpy(points.data(), body.data(), count * sizeof(P));
  for (std::size_t i = 0; i < count; ++i) {
    double c[kD];
    std::memcpy(c, &points[i], sizeof c);
    for (std::size_t k = 0; k < kD; ++k) {
      if (!std::isfinite(c[k])) {
        throw SchemaViolation("/points/" + std::to_string(i) + "/" + std::to_string(k),
                              "coordinates must be finite (point " + std::to_string(i) +
                                  ", bytes " + std::to_string(i * sizeof(P)) + " to " +
                                  std::to_string((i + 1) * sizeof(P)) + ")");
      }
    }
  }
  return points;
}

// Points as raw little-endian float64 (issue 14: pipelines that send
// millions): the body is N x D doubles, the answer the inside bits packed
// (bit i of byte i / 8, least significant first: numpy's
// packbits(bitorder="little")), zeros to a multiple of 8 bytes, then the N
// distances as float64 (+infinity when the scene has no C-obstacle).
ApiResponse PostRawQuery(const RequestContext& ctx, const Scene& scene) {
  static_assert(std::endian::native == std::endian::little, "raw points are little-endian");
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t count = 0;
  const Json doc = RawQueryDocument(ctx, scene.dimension, &count);
  CheckQueryPoints(count, ctx.service);
  const std::string& body = ctx.request.body;
  const std::size_t width = sizeof(double) * static_cast<std::size_t>(scene.dimension);
  if (body.size() != count * width) {
    throw Problem(400, "bad-body", "Body does not match its shape",
                  "shape " + std::to_string(count) + "," + std::to_string(scene.dimension) +
                      " needs " + std::to_string(count * width) +
                      " bytes of float64; the body has " + std::to_string(body.size()));
  }
  const auto parse = std::chrono::steady_clock::now();
  std::vector<gm::Point2> points2;
  std::vector<gm::Point3> points3;
  if (scene.dimension == 2) {
    points2 = RawPoints<gm::Point2>(body, count);
  } else {
    points3 = RawPoints<gm::Point3>(body, count);
  }
  if (ctx.times) ctx.times->parse_ms += ElapsedMs(parse);
  ObjectReader reader(doc, "");
  bool hit = false;
  std::vector<char> inside;
  std::vector<double> distance;
  QueryScene(ctx, scene, reader, points2, points3, &hit, inside, distance);
  const auto encode = std::chrono::steady_clock::now();
  const std::size_t mask_bytes = ((count + 7) / 8 + 7) / 8 * 8;  // the bits, padded to 8 bytes
  std::string out(mask_bytes + count * sizeof(double), '\0');
  for (std::size_t i = 0; i < count; ++i) {
    if (inside[i]) out[i / 8] = static_cast<char>(out[i / 8] | (1u << (i % 8)));
  }
  if (count > 0) std::memcpy(out.data() + mask_bytes, distance.data(), count * sizeof(double));
  if (ctx.times) ctx.times->encode_ms += ElapsedMs(encode);
  ApiResponse r{200, "application/octet-stream", std::move(out), {}};
  r.headers.push_back({"Cspace-Points", std::to_string(count)});
  r.headers.push_back({"Cspace-Cache", hit ? "hit" : "miss"});
  r.headers.push_back({"Cspace-Scene-Version", std::to_string(scene.version)});
  r.headers.push_back({"Cspace-Elapsed-Ms", std::to_string(ElapsedMs(t0))});
  return r;
}

}  // namespace

ApiResponse HandleMetrics(const RequestContext& ctx) {
  const Service& service = ctx.service;
  // The CLI has no metrics: the path is then no route of its.
  if (!service.metrics) throw Problem(404, "not-found", "Not found", "no route /metrics");
  std::string extra;
  auto metric = [&](const char* name, const char* type, const char* help, std::size_t v) {
    extra += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
    extra += std::string(name) + " " + std::to_string(v) + "\n";
  };
  if (service.store) {
    // Left out while the store does not answer.
    if (const std::int64_t n = service.store->Count(); n >= 0)
      metric("cspace_scenes_stored", "gauge", "Scenes in the store.", static_cast<std::size_t>(n));
  }
  if (service.cache) {
    const auto s = service.cache->Stats();
    metric("cspace_cache_hits_total", "counter", "C-space cache hits.", s.hits);
    metric("cspace_cache_misses_total", "counter", "C-space cache misses.", s.misses);
    metric("cspace_cache_bytes", "gauge", "Estimated bytes held by the C-space cache.", s.bytes);
    metric("cspace_cache_entries", "gauge", "C-spaces held.", s.entries);
  }
  if (service.admission) {
    metric("cspace_admission_running", "gauge", "Computations running.",
           service.admission->running());
    metric("cspace_admission_waiting", "gauge", "Computations waiting for a slot.",
           service.admission->waiting());
    metric("cspace_admission_memory_bytes", "gauge",
           "Working memory admitted to the running computations (estimated from their bodies, "
           "plus what their grids and sums asked for).",
           service.admission->memory_in_use());
    metric("cspace_admission_refused_total", "counter",
           "Computations refused with 503 (queue full, no slot or memory in time).",
           service.admission->refused());
    metric("cspace_admission_memory_stalls_broken_total", "counter",
           "Computations refused at once because every running one was waiting for memory.",
           service.admission->stalls_broken());
  }
  ApiResponse r{200, "text/plain; version=0.0.4", service.metrics->Render(extra), {}};
  return r;
}

ApiResponse HandleIndex(const RequestContext&) {
  return ApiResponse{200, "text/html; charset=utf-8", IndexHtml(), {}};
}

ApiResponse HandleListScenes(const RequestContext& ctx) {
  const ApiRequest& request = ctx.request;
  std::int64_t offset = 0, limit = 50, total = 0;
  try {
    if (auto it = request.query.find("offset"); it != request.query.end())
      offset = std::stoll(it->second);
    if (auto it = request.query.find("limit"); it != request.query.end())
      limit = std::stoll(it->second);
  } catch (const std::exception&) {
    throw Problem(400, "bad-query", "Bad query parameter", "offset and limit must be integers");
  }
  if (offset < 0 || limit < 1 || limit > 1000) {
    throw Problem(400, "bad-query", "Bad query parameter",
                  "offset must be >= 0 and limit in 1..1000");
  }
  Json list = Json::array();
  std::string error;
  const std::vector<Scene> scenes = ctx.service.store->List(offset, limit, &total, &error);
  if (!error.empty()) throw StorageProblem("the scenes could not be listed", error);
  for (const Scene& s : scenes) list.push_back(SceneJson(s, false));
  return DocumentResponse(
      ctx, 200, {{"scenes", list}, {"total", total}, {"offset", offset}, {"limit", limit}});
}

ApiResponse HandleCreateScene(const RequestContext& ctx) {
  const SceneBody in = ReadSceneBody(ParseBodyOf(ctx), ctx);
  Scene scene;
  std::string error;
  if (!ctx.service.store->Create(in.name, in.dimension, in.obstacles, &scene, &error))
    throw StorageProblem(error);
  ApiResponse r = DocumentResponse(ctx, 201, SceneJson(scene, false));
  r.headers.push_back({"Location", "/v1/scenes/" + scene.id});
  r.headers.push_back({"ETag", EntityTag(scene.version)});
  return r;
}

// If-None-Match naming the scene's tag (weakly compared, RFC 9110 13.1.2) or
// "*": 304 without a body.
ApiResponse HandleGetScene(const RequestContext& ctx) {
  const Scene scene = LoadScene(ctx.service, ctx.params[0]);
  const std::string tag = EntityTag(scene.version);
  for (const std::string_view t : HeaderItems(ctx.request.if_none_match)) {
    if (t == "*" || t == tag || t == "W/" + tag) {
      ApiResponse unchanged{304, "", "", {}};
      unchanged.headers.push_back({"ETag", tag});
      return unchanged;
    }
  }
  ApiResponse r = DocumentResponse(ctx, 200, SceneJson(scene, true));
  r.headers.push_back({"ETag", tag});
  return r;
}

ApiResponse HandleReplaceScene(const RequestContext& ctx) {
  const std::string& id = ctx.params[0];
  const SceneBody in = ReadSceneBody(ParseBodyOf(ctx), ctx, /*replace=*/true);
  const WriteCondition condition = ReadWriteCondition(ctx, in.version);
  Scene scene;
  const WriteResult r = ctx.service.store->Replace(id, in.name, in.dimension, in.obstacles,
                                                   condition.version, &scene);
  if (auto refused = NotWritten(id, condition, r, "the scene could not be stored")) return *refused;
  if (ctx.service.cache) ctx.service.cache->EraseScene(id);
  ApiResponse out = DocumentResponse(ctx, 200, SceneJson(scene, false));
  out.headers.push_back({"ETag", EntityTag(scene.version)});
  return out;
}

ApiResponse HandleDeleteScene(const RequestContext& ctx) {
  const std::string& id = ctx.params[0];
  const WriteCondition condition = ReadWriteCondition(ctx, std::nullopt);
  const WriteResult r = ctx.service.store->Delete(id, condition.version);
  if (auto refused = NotWritten(id, condition, r, "the scene could not be deleted"))
    return *refused;
  if (ctx.service.cache) ctx.service.cache->EraseScene(id);
  return ApiResponse{204, "", "", {}};
}

// The scene is loaded before the body is read: a missing scene is a 404
// whatever the body holds.
ApiResponse HandleRenderScene(const RequestContext& ctx) {
  return RenderScene(ctx, LoadScene(ctx.service, ctx.params[0]));
}

ApiResponse HandleSceneCspace(const RequestContext& ctx) {
  const Scene scene = LoadScene(ctx.service, ctx.params[0]);
  return PostCspace(ctx, scene, ParseBodyOf(ctx));
}

ApiResponse HandleScenePlan(const RequestContext& ctx) {
  const Scene scene = LoadScene(ctx.service, ctx.params[0]);
  return PostPlan(ctx, scene, ParseBodyOf(ctx));
}

// A turning robot in a 2D scene: the body of /v1/plan/se2 without
// obstacles; the layers cached per (robot, reference, headings, tolerance).
ApiResponse HandleScenePlanSe2(const RequestContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = LoadScene(ctx.service, ctx.params[0]);
  if (scene.dimension != 2) {
    throw SchemaViolation("/robot",
                          "a turning robot plans in a 2D scene; scene " + scene.id + " is 3D");
  }
  RefuseGridScene(scene, "a turning robot's plan");
  const Json body = ParseBodyOf(ctx);
  ObjectReader reader(body, "");
  Se2Input in;
  in.obstacles =
      DecodeObstacles(ParseDocument(scene.obstacles), ctx.limits, in.pointers, in.vertices);
  ReadSe2Robot(reader, ctx.limits, in);
  const Se2PlanQuery q = ReadSe2PlanQuery(reader, ctx, in.headings);
  reader.Finish();
  const Json* reference = body.contains("reference") ? &body["reference"] : nullptr;
  const std::string key = RobotKey(scene, "se2\n" + std::to_string(in.headings) + '\n',
                                   body["robot"], reference, in.tolerance);
  std::shared_ptr<const CachedCspace> c = ctx.service.cache ? ctx.service.cache->Get(key) : nullptr;
  const bool hit = c != nullptr;
  if (!hit) {
    c = std::make_shared<CachedCspace>(BuildLayers(in, q.query.deadline, ctx));
    if (ctx.service.cache) ctx.service.cache->Put(key, c);
  }
  Json out = RunPlanSe2(c->layers(), in, q, ctx, t0);
  out["stats"].update(CacheStats(hit, scene));
  return DocumentResponse(ctx, 200, out);
}

ApiResponse HandleSceneQuery(const RequestContext& ctx) {
  const Scene scene = LoadScene(ctx.service, ctx.params[0]);
  if (IsRawPoints(ctx.request.content_type)) return PostRawQuery(ctx, scene);
  return PostQuery(ctx, scene, ParseBodyOf(ctx));
}

}  // namespace cspace::server::internal
