// The one route table: every route's method, path template and use case, and
// the dispatch over it (matching, 404/405, the token, the response format).
#include "cspace/server/route_table.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>

#include "cspace/geometry/grid_mesh.h"
#include "cspace/server/problem.h"
#include "cspace/server/scene_store.h"
#include "render_svg.h"
#include "route_support.h"
#include "route_table_internal.h"
#include "routes.h"

namespace cspace::server {
namespace internal {
namespace {

using Handler = ApiResponse (*)(const RequestContext&);

enum Flags : unsigned {
  kComputes = 1,    // waits for a computation slot (admission.h)
  kNeedsStore = 2,  // served only by a process with a scene store
  kNeedsToken = 4,  // mutates stored scenes: needs the bearer token when one is set
};

struct Route {
  RouteInfo info;
  Handler handler;
  unsigned flags = 0;
  std::string_view alias = {};  // another path answering the same (metrics: the template's label)
};

// The response format of a route that can answer OBJ: the body's "format"
// member (removed before the use case sees the body) or else the query's.
bool WantsObj(const RouteInfo& route, const ApiRequest& request, Json& body) {
  std::string format = request.format;
  if (route.obj && body.is_object() && body.contains("format")) {
    const Json& f = body["format"];
    if (!f.is_string()) throw SchemaViolation("/format", "expected \"json\" or \"obj\"");
    format = f.get<std::string>();
    body.erase("format");
    if (format != "json" && format != "obj") {
      throw SchemaViolation("/format", "expected \"json\" or \"obj\", got \"" + format + "\"");
    }
  }
  if (format.empty() || format == "json") return false;
  if (!route.obj) {
    throw Problem(400, "bad-query", "Bad query parameter",
                  "format=" + format + ": " + std::string(route.path) + " answers JSON only");
  }
  if (format != "obj") {
    throw Problem(400, "bad-query", "Bad query parameter",
                  "format must be json or obj, got " + format);
  }
  return true;
}

}  // namespace

Json ParseBodyOf(const RequestContext& ctx) {
  if (IsRawPoints(ctx.request.content_type)) {
    throw Problem(415, "unsupported-media-type", "Unsupported media type",
                  "application/octet-stream (raw float64 points) is taken only by POST "
                  "/v1/scenes/{id}/query; " +
                      std::string(ctx.route.path) +
                      " takes application/json, application/cbor or application/msgpack");
  }
  const auto t0 = std::chrono::steady_clock::now();
  Json body =
      ParseBody(ctx.request.body, ctx.limits, FormatOfContentType(ctx.request.content_type));
  if (ctx.times) ctx.times->parse_ms += ElapsedMs(t0);
  return body;
}

ApiResponse DocumentResponse(const RequestContext& ctx, int status, const Json& document) {
  const auto t0 = std::chrono::steady_clock::now();
  const BodyFormat format = FormatOfAccept(ctx.request.accept);
  ApiResponse r{status, MediaType(format), EncodeDocument(document, format), {}};
  if (ctx.times) ctx.times->encode_ms += ElapsedMs(t0);
  return r;
}

namespace {

// The body of a stateless route: parsed (a GET's is the empty object) and
// its format chosen (true: OBJ).
Json StatelessBody(const RequestContext& ctx, bool* obj) {
  const ApiRequest& request = ctx.request;
  Json body = request.method == "GET" ? Json::object() : ParseBodyOf(ctx);
  *obj = WantsObj(ctx.route, request, body);
  return body;
}

// A stateless use case behind a route, its document sent as JSON.
template <Json (*UseCase)(const Json&, const RequestContext&)>
ApiResponse Stateless(const RequestContext& ctx) {
  bool obj = false;
  const Json body = StatelessBody(ctx, &obj);
  return DocumentResponse(ctx, 200, UseCase(body, ctx));
}

// A 3D use case: its document as JSON, or its polytopes as Wavefront OBJ.
template <Solids3 (*UseCase)(const Json&, const RequestContext&)>
ApiResponse StatelessSolids(const RequestContext& ctx) {
  bool obj = false;
  const Json body = StatelessBody(ctx, &obj);
  const Solids3 out = UseCase(body, ctx);
  if (!obj) return DocumentResponse(ctx, 200, out.document);
  const auto t0 = std::chrono::steady_clock::now();
  std::string text = EncodeObj(out.polytopes, "cspace " + std::string(ctx.route.path));
  if (ctx.times) ctx.times->encode_ms += ElapsedMs(t0);
  return ApiResponse{200, "model/obj", std::move(text), {}};
}

// A grid answer's picture: "format": "svg" (or ?format=svg), with "slice"
// the z layer (3D; the middle one by default). Both members are taken out of
// the body before the use case reads it. -1: not asked for.
int SvgSlice(const ApiRequest& request, Json& body) {
  bool svg = request.format == "svg";
  if (body.is_object() && body.contains("format") && body["format"] == "svg") {
    svg = true;
    body.erase("format");
  }
  const Json* slice = body.is_object() && body.contains("slice") ? &body["slice"] : nullptr;
  if (slice != nullptr && !svg) throw SchemaViolation("/slice", "slice goes with format svg");
  if (!svg) return -1;
  int k = -2;  // the middle layer, once the frame is known
  if (slice != nullptr) {
    if (!slice->is_number_integer() || slice->get<long long>() < 0 ||
        slice->get<long long>() > 1000000) {
      throw SchemaViolation("/slice", "expected a layer index from 0");
    }
    k = static_cast<int>(slice->get<long long>());
    body.erase("slice");
  }
  return k;
}

constexpr std::size_t kMaxObjTriangles = std::size_t{4} << 20;

// A grid use case: its document as JSON, (3D) the boundary of its set cells
// as Wavefront OBJ (MarchingCubes), or a slice as SVG.
template <GridAnswer (*UseCase)(const Json&, const RequestContext&)>
ApiResponse StatelessGrid(const RequestContext& ctx) {
  Json body = ParseBodyOf(ctx);
  ApiRequest request = ctx.request;
  const int slice = SvgSlice(request, body);
  if (slice != -1) request.format.clear();
  const bool obj = WantsObj(ctx.route, request, body);
  const GridAnswer out = UseCase(body, ctx);
  const geometry::BitGrid& cells = out.cspace.cells;
  const geometry::GridFrame& f = cells.frame();
  if (slice != -1) {
    const int k = slice == -2 ? f.nz / 2 : slice;
    if (k >= f.nz) {
      throw SchemaViolation("/slice", "the frame has " + std::to_string(f.nz) + " layers");
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::string svg = RenderGridSliceSvg(cells, k, &out.cspace.obstacle);
    if (ctx.times) ctx.times->encode_ms += ElapsedMs(t0);
    return ApiResponse{200, "image/svg+xml", std::move(svg), {}};
  }
  if (!obj) return DocumentResponse(ctx, 200, GridCspaceDocument(out.cspace, out.rows, out.t0));
  if (f.Dimension() != 3) {
    throw SchemaViolation("/format", "OBJ meshes a 3D grid; a 2D frame answers JSON or SVG");
  }
  const auto t0 = std::chrono::steady_clock::now();
  // About 50 bytes of OBJ a triangle: at most some 200 MB of text.
  const auto mesh = geometry::MarchingCubes(cells, kMaxObjTriangles);
  if (!mesh.ok()) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit", mesh.error().message,
                  {{"/format", "the grid's boundary is too large for OBJ; ask for JSON"}},
                  "too_many_cells");
  }
  std::string text = EncodeObj(mesh.value(), "cspace " + std::string(ctx.route.path) +
                                                 ": boundary of the set cells by marching "
                                                 "cubes");
  if (ctx.times) ctx.times->encode_ms += ElapsedMs(t0);
  return ApiResponse{200, "model/obj", std::move(text), {}};
}

// clang-format off
const std::array kTable = {
  Route{{"GET", "/", "the web page", ""}, &HandleIndex, 0, "/index.html"},
  Route{{"GET", "/metrics", "Prometheus metrics", ""}, &HandleMetrics},
  Route{{"GET", "/v1/health", "readiness: the version and the scene store's state (503: unreachable)",
         ""}, &HandleHealth},
  Route{{"GET", "/v1/health/live", "liveness: the process answers (the store is not asked)", ""},
        &HandleLive},
  Route{{"GET", "/v1/version", "the version and the routes it answers", ""},
        &Stateless<HandleVersion>},
  Route{{"POST", "/v1/minkowski/2d", "Minkowski sum of two polygons with holes", "minkowski2d"},
        &Stateless<HandleMinkowski2d>, kComputes},
  Route{{"POST", "/v1/cspace/2d", "C-obstacles of polygons for a translating polygon", "cspace2d"},
        &Stateless<HandleCspace2d>, kComputes},
  Route{{"POST", "/v1/plan/2d", "a path on a grid over C-obstacles or an occupancy grid", "plan2d"},
        &Stateless<HandlePlan2d>, kComputes},
  Route{{"POST", "/v1/cspace/se2", "orientation layers of C-obstacles for a turning robot",
         "cspacese2"}, &Stateless<HandleCspaceSe2>, kComputes},
  Route{{"POST", "/v1/plan/se2", "a path over (x, y, theta) for a robot that turns", "planse2"},
        &Stateless<HandlePlanSe2>, kComputes},
  Route{{"POST", "/v1/minkowski/3d", "Minkowski sum of two convex polytopes (or parts)",
         "minkowski3d", true}, &StatelessSolids<HandleMinkowski3d>, kComputes},
  Route{{"POST", "/v1/cspace/3d", "C-obstacles of polytopes for a translating polytope", "cspace3d",
         true}, &StatelessSolids<HandleCspace3d>, kComputes},
  Route{{"POST", "/v1/plan/3d", "a path on a voxel grid over 3D C-obstacles", "plan3d"},
        &Stateless<HandlePlan3d>, kComputes},
  Route{{"POST", "/v1/cspace/grid", "a C-space grid by volume translation (solids, occupancy, SDF)",
         "cspacegrid", true}, &StatelessGrid<HandleCspaceGrid>, kComputes},
  Route{{"POST", "/v1/minkowski/implicit", "Minkowski sum of two implicit solids on a grid",
         "minkowskiimplicit", true}, &StatelessGrid<HandleMinkowskiImplicit>, kComputes},
  Route{{"GET", "/v1/scenes", "list stored scenes", ""}, &HandleListScenes, kNeedsStore},
  Route{{"POST", "/v1/scenes", "store a scene", ""}, &HandleCreateScene,
        kComputes | kNeedsStore | kNeedsToken},
  Route{{"GET", "/v1/scenes/{id}", "a stored scene", ""}, &HandleGetScene, kNeedsStore},
  Route{{"PUT", "/v1/scenes/{id}", "replace a stored scene", ""}, &HandleReplaceScene,
        kComputes | kNeedsStore | kNeedsToken},
  Route{{"DELETE", "/v1/scenes/{id}", "delete a stored scene", ""}, &HandleDeleteScene,
        kNeedsStore | kNeedsToken},
  Route{{"GET", "/v1/scenes/{id}/render.svg", "a picture of a 2D scene", ""}, &HandleRenderScene,
        kComputes | kNeedsStore},
  Route{{"POST", "/v1/scenes/{id}/cspace", "a stored scene's C-space (cached)", ""},
        &HandleSceneCspace, kComputes | kNeedsStore},
  Route{{"POST", "/v1/scenes/{id}/plan", "a path in a stored scene", ""}, &HandleScenePlan,
        kComputes | kNeedsStore},
  Route{{"POST", "/v1/scenes/{id}/plan/se2", "a path for a turning robot in a stored 2D scene",
         ""}, &HandleScenePlanSe2, kComputes | kNeedsStore},
  Route{{"POST", "/v1/scenes/{id}/query", "inside and clearance of points in a stored scene", ""},
        &HandleSceneQuery, kComputes | kNeedsStore},
};
// clang-format on

// Segment by segment; a "{...}" segment of the template matches any one
// segment of the path (its value is appended to params).
bool Matches(std::string_view tmpl, std::string_view path, std::vector<std::string>* params) {
  if (tmpl.empty() || path.empty() || tmpl[0] != '/' || path[0] != '/') return false;
  std::size_t i = 1, j = 1;
  for (;;) {
    const std::size_t ti = std::min(tmpl.find('/', i), tmpl.size());
    const std::size_t pj = std::min(path.find('/', j), path.size());
    const std::string_view t = tmpl.substr(i, ti - i), p = path.substr(j, pj - j);
    if (t.size() >= 2 && t.front() == '{' && t.back() == '}') {
      if (params) params->emplace_back(p);
    } else if (t != p) {
      return false;
    }
    const bool t_end = ti == tmpl.size(), p_end = pj == path.size();
    if (t_end || p_end) return t_end && p_end;
    i = ti + 1;
    j = pj + 1;
  }
}

bool PathMatches(const Route& route, std::string_view path, std::vector<std::string>* params) {
  return Matches(route.info.path, path, params) || (!route.alias.empty() && route.alias == path);
}

// The whole header value against the whole expected value, in time that
// depends only on their lengths (no early exit at the first differing byte),
// so a client cannot find the token byte by byte from response times. A value
// with a control character (a NUL after the right token, say) never matches.
bool TokenMatches(const std::string& given, const std::string& expected) {
  unsigned diff = given.size() == expected.size() ? 0u : 1u;
  for (std::size_t i = 0; i < given.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(given[i]);
    diff |= (c < 0x20 || c == 0x7f) ? 1u : 0u;
    diff |= c ^ static_cast<unsigned char>(expected[i % std::max<std::size_t>(expected.size(), 1)]);
  }
  return diff == 0;
}

void RequireToken(const Service& service, const ApiRequest& request) {
  if (service.token.empty()) return;
  // The scheme is case-insensitive (RFC 9110 11.1); the token is compared whole.
  const std::string& auth = request.authorization;
  const bool bearer = auth.size() > 7 && auth[6] == ' ' &&
                      std::equal(auth.begin(), auth.begin() + 6, "bearer", [](char a, char b) {
                        return std::tolower(static_cast<unsigned char>(a)) == b;
                      });
  if (bearer && TokenMatches(auth.substr(7), service.token)) return;
  throw Problem(401, "unauthorized", "Unauthorized",
                request.authorization.empty() ? "this route needs Authorization: Bearer <token>"
                                              : "the bearer token is not valid");
}

// A write to a store served read-only (--read-only): the method is not
// allowed here, and Allow names the methods on this path that only read.
ApiResponse ReadOnlyRefusal(const ApiRequest& request) {
  std::string allow;
  for (const Route& route : kTable) {
    std::vector<std::string> params;
    if ((route.flags & kNeedsToken) != 0 || !PathMatches(route, request.path, &params)) continue;
    allow += (allow.empty() ? "" : ", ") + std::string(route.info.method);
  }
  const Problem p(405, "method-not-allowed", "Method not allowed",
                  "the server serves its scene store read-only (--read-only): " + request.method +
                      " " + request.path + " would write it",
                  {}, "read_only");
  return ApiResponse{405, "application/problem+json", p.Body(), allow};
}

}  // namespace

MatchedRoute MatchRoute(const ApiRequest& request) {
  MatchedRoute m;
  for (const Route& route : kTable) {
    std::vector<std::string> params;
    if (!PathMatches(route, request.path, &params)) continue;
    if (m.label.empty()) m.label = route.info.path;
    m.needs_store |= (route.flags & kNeedsStore) != 0;
    if (route.info.method != request.method) {
      m.allow += (m.allow.empty() ? "" : ", ") + std::string(route.info.method);
      continue;
    }
    m.route = &route.info;
    m.handler = route.handler;
    m.params = std::move(params);
    m.computes = (route.flags & kComputes) != 0;
    m.needs_token = (route.flags & kNeedsToken) != 0;
    m.allow.clear();
    return m;
  }
  return m;
}

ApiResponse RunRoute(const MatchedRoute& m, const ApiRequest& request, const ApiLimits& limits,
                     const Service& service, AdmissionSlot* slot, RequestTimes* times) {
  if (m.needs_store && !service.store) {
    throw Problem(404, "not-found", "Not found",
                  "stored scenes are served by cspace-server, not by this process");
  }
  if (m.route == nullptr) {
    if (m.allow.empty()) throw Problem(404, "not-found", "Not found", "no route " + request.path);
    Problem p(405, "method-not-allowed", "Method not allowed",
              request.method + " is not allowed on " + request.path + "; allowed: " + m.allow);
    return ApiResponse{405, "application/problem+json", p.Body(), m.allow};
  }
  if (m.needs_token) RequireToken(service, request);
  if (m.needs_token && service.store->read_only()) return ReadOnlyRefusal(request);
  const RequestContext ctx{request, limits, service, *m.route, m.params, slot, times};
  return m.handler(ctx);
}

}  // namespace internal

const std::vector<RouteInfo>& Routes() {
  static const std::vector<RouteInfo> routes = [] {
    std::vector<RouteInfo> out;
    for (const internal::Route& r : internal::kTable) out.push_back(r.info);
    return out;
  }();
  return routes;
}

std::string RouteLabel(std::string_view path) {
  ApiRequest request;
  request.path = std::string(path);
  return internal::MatchRoute(request).label;
}

}  // namespace cspace::server
