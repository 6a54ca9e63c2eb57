#include "cspace/server/api.h"

#include <array>
#include <cstdio>
#include <exception>
#include <string_view>

#include "admission.h"
#include "cspace/server/json_codec_3d.h"
#include "cspace/server/problem.h"
#include "routes.h"
#include "version.h"

namespace cspace::server {
namespace {

using Handler = Json (*)(const Json&, const ApiLimits&);

struct Route {
  std::string_view method;
  std::string_view path;
  Handler handler;
  bool obj = false;  // answers Wavefront OBJ with ?format=obj or "format": "obj"
};

constexpr std::array kRoutes = {
    Route{"GET", "/v1/health", &internal::HandleHealth},
    Route{"POST", "/v1/minkowski/2d", &internal::HandleMinkowski2d},
    Route{"POST", "/v1/cspace/2d", &internal::HandleCspace2d},
    Route{"POST", "/v1/plan/2d", &internal::HandlePlan2d},
    Route{"POST", "/v1/minkowski/3d", &internal::HandleMinkowski3d, true},
    Route{"POST", "/v1/cspace/3d", &internal::HandleCspace3d, true},
    Route{"POST", "/v1/plan/3d", &internal::HandlePlan3d},
};

// The response format of a route that can answer OBJ: the body's "format"
// member (removed before the handler sees the body) or else the query's.
bool WantsObj(const Route& route, const ApiRequest& request, Json& body) {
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

ApiResponse ObjResponse(const Json& out, std::string_view path) {
  std::vector<const Json*> polytopes;
  for (const char* key : {"parts", "obstacles"}) {
    if (out.contains(key)) {
      for (const Json& p : out[key]) polytopes.push_back(&p);
    }
  }
  if (polytopes.empty()) polytopes.push_back(&out);
  return ApiResponse{200, "model/obj", EncodeObj(polytopes, "cspace " + std::string(path)), {}};
}

// Nesting depth of arrays and objects, outside strings. A cheap pre-pass so a
// pathological body ("[[[[...") is refused before the parser allocates for it.
int JsonDepth(std::string_view text) {
  int depth = 0, max_depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      max_depth = std::max(max_depth, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return max_depth;
}

}  // namespace

namespace internal {
Json ParseBody(const std::string& body, const ApiLimits& limits) {
  if (body.size() > limits.max_body_bytes) {
    throw Problem(413, "payload-too-large", "Payload too large",
                  "the body has " + std::to_string(body.size()) + " bytes; the limit is " +
                      std::to_string(limits.max_body_bytes));
  }
  if (JsonDepth(body) > limits.max_json_depth) {
    throw Problem(
        400, "malformed-json", "Malformed JSON",
        "JSON nesting is deeper than " + std::to_string(limits.max_json_depth) + " levels");
  }
  try {
    return Json::parse(body);
  } catch (const Json::exception& e) {
    throw Problem(400, "malformed-json", "Malformed JSON", e.what());
  }
}
}  // namespace internal

namespace {

ApiResponse FromProblem(const Problem& p) {
  return ApiResponse{p.status(), "application/problem+json", p.Body(), {}};
}

ApiResponse Dispatch(const ApiRequest& request, const ApiLimits& limits, const Service& service) {
  if (auto scene = internal::DispatchService(request, limits, service)) return *std::move(scene);
  std::string allow;
  for (const Route& route : kRoutes) {
    if (route.path != request.path) continue;
    if (route.method != request.method) {
      allow += (allow.empty() ? "" : ", ") + std::string(route.method);
      continue;
    }
    if (request.body.size() > limits.max_body_bytes) {
      throw Problem(413, "payload-too-large", "Payload too large",
                    "the body has " + std::to_string(request.body.size()) +
                        " bytes; the limit is " + std::to_string(limits.max_body_bytes));
    }
    Json body = route.method == "GET" ? Json::object() : internal::ParseBody(request.body, limits);
    const bool obj = WantsObj(route, request, body);
    const Json out = route.handler(body, limits);
    ApiResponse r =
        obj ? ObjResponse(out, route.path) : ApiResponse{200, "application/json", out.dump(), {}};
    r.route = std::string(route.path);
    return r;
  }
  if (!allow.empty()) {
    ApiResponse r = FromProblem(
        Problem(405, "method-not-allowed", "Method not allowed",
                request.method + " is not allowed on " + request.path + "; allowed: " + allow));
    r.allow = allow;
    return r;
  }
  throw Problem(404, "not-found", "Not found", "no route " + request.path);
}

// The route template of a path, for metrics: the path itself for the fixed
// routes, "/v1/scenes/{id}..." for scene paths, empty for anything else.
std::string RouteTemplate(const std::string& path) {
  for (const Route& route : kRoutes) {
    if (route.path == path) return path;
  }
  if (path == "/" || path == "/index.html" || path == "/metrics" || path == "/v1/scenes") {
    return path == "/index.html" ? "/" : path;
  }
  const std::string prefix = "/v1/scenes/";
  if (path.compare(0, prefix.size(), prefix) != 0) return {};
  const std::size_t slash = path.find('/', prefix.size());
  if (slash == std::string::npos) return "/v1/scenes/{id}";
  const std::string action = path.substr(slash + 1);
  for (const char* a : {"cspace", "plan", "query", "render.svg"}) {
    if (action == a) return "/v1/scenes/{id}/" + action;
  }
  return {};
}

// Requests that compute: every POST and PUT (sums, plans, queries, scene
// writes, which validate geometry) and the pictures. Reads, deletes, health
// and metrics are cheap and bypass admission.
bool Computes(const ApiRequest& request) {
  const std::string_view svg = "/render.svg";
  return request.method == "POST" || request.method == "PUT" || request.method == "PATCH" ||
         (request.path.size() >= svg.size() &&
          request.path.compare(request.path.size() - svg.size(), svg.size(), svg) == 0);
}

ApiResponse Overloaded(const std::string& detail) {
  ApiResponse r = FromProblem(Problem(503, "overloaded", "Server busy", detail, {}, "overloaded"));
  r.headers.push_back({"Retry-After", "1"});
  return r;
}

ApiResponse HandleOrProblem(const ApiRequest& request, const ApiLimits& base,
                            const Service& service) {
  try {
    ApiLimits limits = base;
    limits.cancel = request.cancel;
    Admission* admission = Computes(request) ? service.admission : nullptr;
    const std::size_t bytes = Admission::EstimateBytes(request.body.size());
    if (admission != nullptr) {
      const auto wait = std::chrono::milliseconds(static_cast<long>(service.admission_wait_ms));
      switch (admission->Enter(geometry::Deadline::In(wait).WithCancel(request.cancel), bytes)) {
        case Admission::Outcome::kAdmitted:
          break;
        case Admission::Outcome::kQueueFull:
          return Overloaded("every computation slot is busy and the queue is full; retry later");
        case Admission::Outcome::kGaveUp:
          return Overloaded("no computation slot freed in time; retry later");
      }
    }
    const AdmissionSlot slot(admission, bytes);
    return Dispatch(request, limits, service);
  } catch (const Problem& p) {
    return FromProblem(p);
  } catch (const std::bad_alloc&) {
    return FromProblem(Problem(503, "out-of-memory", "Out of memory",
                               "the request needed more memory than is available"));
  } catch (const std::exception& e) {
    // The cause (a source file and line for a broken invariant) is for the
    // log; the client learns only that it is a bug of ours.
    std::fprintf(stderr, "cspace-server: internal error on %s %s: %s\n", request.method.c_str(),
                 request.path.c_str(), e.what());
    return FromProblem(Problem(500, "internal", "Internal error",
                               "an internal error occurred; it has been logged"));
  } catch (...) {
    std::fprintf(stderr, "cspace-server: internal error on %s %s: unknown exception\n",
                 request.method.c_str(), request.path.c_str());
    return FromProblem(Problem(500, "internal", "Internal error",
                               "an internal error occurred; it has been logged"));
  }
}

}  // namespace

Api::Api(ApiLimits limits, Service service) : limits_(limits), service_(std::move(service)) {}

ApiResponse Api::Handle(const ApiRequest& request) const {
  ApiResponse r = HandleOrProblem(request, limits_, service_);
  r.route = RouteTemplate(request.path);
  return r;
}

const char* Version() { return kVersion; }

namespace internal {

Json HandleHealth(const Json&, const ApiLimits&) {
  return {{"status", "ok"}, {"version", kVersion}};
}

}  // namespace internal
}  // namespace cspace::server
