#pragma once
// Internal: what one request carries through its use case, apart from the
// server's configuration (STYLE.md, "per-request state travels in an explicit
// context argument"): its limits, its cancel flag, its path parameters and the
// stateful parts of the process.

#include <atomic>
#include <string>
#include <vector>

#include "admission.h"
#include "cspace/server/api.h"
#include "cspace/server/route_table.h"

namespace cspace::server::internal {

// Where a request's time went, for its Server-Timing header (W3C): waiting
// for admission, parsing the body, validating its geometry, encoding the
// answer, in milliseconds; the rest of its handling (decoding, the
// computation) is compute.
struct RequestTimes {
  double queue_ms = 0, parse_ms = 0, validate_ms = 0, encode_ms = 0;
};

struct RequestContext {
  const ApiRequest& request;
  const ApiLimits& limits;
  const Service& service;
  const RouteInfo& route;  // the matched route
  // The values of the route template's {...} segments, in order
  // ("/v1/scenes/{id}/plan" on "/v1/scenes/ab12/plan" gives {"ab12"}).
  std::vector<std::string> params = {};
  // The request's computation slot, to grow its memory once a use case knows
  // what it needs (a planning grid); null when the route does not compute.
  AdmissionSlot* slot = nullptr;
  // Filled in by ParseBodyOf and EncodeJson (routes.h); null in tests.
  RequestTimes* times = nullptr;

  // True once the client has gone; every deadline of the request checks it.
  const std::atomic<bool>* cancel() const { return request.cancel; }
};

}  // namespace cspace::server::internal
