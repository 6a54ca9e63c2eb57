#pragma once
// Internal: the route handlers. Each takes the parsed body and returns the
// 200 response document, or throws Problem.

#include "cspace/server/api.h"
#include "cspace/server/json_codec.h"

namespace cspace::server::internal {

Json HandleHealth(const Json& body, const ApiLimits& limits);
Json HandleMinkowski2d(const Json& body, const ApiLimits& limits);
Json HandleCspace2d(const Json& body, const ApiLimits& limits);

}  // namespace cspace::server::internal
