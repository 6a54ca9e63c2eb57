#pragma once
// Internal: the dispatch over the route table, used by Api (api.cpp).

#include <string>
#include <vector>

#include "cspace/server/api.h"
#include "cspace/server/route_table.h"
#include "request_context.h"

namespace cspace::server::internal {

struct MatchedRoute {
  const RouteInfo* route = nullptr;  // null: no route has this method and path
  ApiResponse (*handler)(const RequestContext&) = nullptr;
  std::vector<std::string> params;
  bool computes = false;     // the use case waits for a computation slot
  bool needs_store = false;  // the path belongs to the stored scenes
  bool needs_token = false;
  std::string allow;  // with no route: the methods the path accepts (empty: 404, else 405)
  std::string label;  // the metrics label of the path (RouteLabel), whatever the method
};

// The route of (method, path); cheap, no I/O, never throws.
MatchedRoute MatchRoute(const ApiRequest& request);

// Answers the matched route: 404 or 405 without one, 401 without the token,
// else its use case. Throws Problem.
ApiResponse RunRoute(const MatchedRoute& match, const ApiRequest& request, const ApiLimits& limits,
                     const Service& service, AdmissionSlot* slot, RequestTimes* times);

}  // namespace cspace::server::internal
