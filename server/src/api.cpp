#include "cspace/server/api.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string_view>

#include "admission.h"
#include "cspace/server/json_codec_3d.h"
#include "cspace/server/problem.h"
#include "cspace/server/scene_store.h"
#include "json_document.h"
#include "request_context.h"
#include "route_support.h"
#include "route_table_internal.h"
#include "routes.h"
#include "version.h"

namespace cspace::server {

namespace internal {
Json ParseBody(const std::string& body, const ApiLimits& limits, BodyFormat format) {
  if (body.size() > limits.max_body_bytes) {
    throw Problem(413, "payload-too-large", "Payload too large",
                  "the body has " + std::to_string(body.size()) + " bytes; the limit is " +
                      std::to_string(limits.max_body_bytes));
  }
  try {
    // The depth is checked as containers open, so "[[[[..." is refused
    // before the parser allocates (or, for CBOR, recurses) any further.
    return ParseDocument(body, format,
                         static_cast<std::size_t>(std::max(0, limits.max_json_depth)));
  } catch (const DocumentRefused& e) {
    // One problem type for every format (the vocabulary's), titled by it.
    const std::string what = FormatName(format);
    throw Problem(400, "malformed-json", "Malformed " + what, what + " " + e.what());
  } catch (const Json::exception& e) {
    throw Problem(400, "malformed-json", std::string("Malformed ") + FormatName(format), e.what());
  }
}
}  // namespace internal

namespace {

// An overloaded server says when to come back, whichever step refused.
ApiResponse FromProblem(const Problem& p) {
  ApiResponse r{p.status(), "application/problem+json", p.Body(), {}};
  if (p.code() == "overloaded") r.headers.push_back({"Retry-After", "1"});
  return r;
}

// W3C Server-Timing: queue (admission), parse, validate (the geometry's
// validity), compute (decoding and the computation: what is left), encode,
// and total, from the whole body received to the answer ready, in
// milliseconds.
std::string ServerTiming(const internal::RequestTimes& t,
                         std::chrono::steady_clock::time_point t0) {
  const double total = internal::ElapsedMs(t0);
  const double compute =
      std::max(0.0, total - t.queue_ms - t.parse_ms - t.validate_ms - t.encode_ms);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "queue;dur=%.3f, parse;dur=%.3f, validate;dur=%.3f, compute;dur=%.3f, "
                "encode;dur=%.3f, total;dur=%.3f",
                t.queue_ms, t.parse_ms, t.validate_ms, compute, t.encode_ms, total);
  return buf;
}

ApiResponse Overloaded(const std::string& detail) {
  return FromProblem(Problem(503, "overloaded", "Server busy", detail, {}, "overloaded"));
}

ApiResponse HandleOrProblem(const internal::MatchedRoute& match, const ApiRequest& request,
                            const ApiLimits& limits, const Service& service,
                            internal::RequestTimes* times) {
  try {
    Admission* admission = match.computes ? service.admission : nullptr;
    const std::size_t bytes =
        IsRawPoints(request.content_type)
            ? Admission::EstimateRawBytes(request.body.size())
            : Admission::EstimateBytes(
                  request.body.size(),
                  FormatOfContentType(request.content_type) != BodyFormat::kJson);
    const auto queued = std::chrono::steady_clock::now();
    const auto wait = std::chrono::milliseconds(static_cast<long>(service.admission_wait_ms));
    if (admission != nullptr) {
      switch (admission->Enter(geometry::Deadline::In(wait).WithCancel(request.cancel), bytes)) {
        case Admission::Outcome::kAdmitted:
          break;
        case Admission::Outcome::kQueueFull:
          return Overloaded("every computation slot is busy and the queue is full; retry later");
        case Admission::Outcome::kGaveUp:
          return Overloaded("no computation slot freed in time; retry later");
      }
    }
    times->queue_ms = internal::ElapsedMs(queued);
    AdmissionSlot slot(admission, bytes, wait, request.cancel);
    return internal::RunRoute(match, request, limits, service, &slot, times);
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
  const auto t0 = std::chrono::steady_clock::now();
  const internal::MatchedRoute match = internal::MatchRoute(request);
  internal::RequestTimes times;
  ApiResponse r = HandleOrProblem(match, request, limits_, service_, &times);
  r.route = match.label;
  r.headers.push_back({"Server-Timing", ServerTiming(times, t0)});
  return r;
}

const char* Version() { return kVersion; }

namespace internal {

ApiResponse HandleHealth(const RequestContext& ctx) {
  Json out = {{"status", "ok"}, {"version", kVersion}};
  int status = 200;
  if (const SceneStore* store = ctx.service.store) {
    std::string error;
    Json state = {{"kind", store->kind()}, {"state", "ok"}};
    if (!store->Reachable(&error)) {
      state["state"] = "unreachable";
      state["error"] = error;
      out["status"] = "unavailable";
      status = 503;
    }
    out["store"] = std::move(state);
  }
  return DocumentResponse(ctx, status, out);
}

ApiResponse HandleLive(const RequestContext& ctx) {
  return DocumentResponse(ctx, 200, {{"status", "ok"}, {"version", kVersion}});
}

Json HandleVersion(const Json&, const RequestContext&) {
  Json routes = Json::array();
  for (const RouteInfo& r : Routes()) routes.push_back({{"method", r.method}, {"path", r.path}});
  return {{"version", kVersion}, {"routes", std::move(routes)}};
}

}  // namespace internal
}  // namespace cspace::server
