#pragma once
// Internal: decoding and error mapping shared by the geometry routes.

#include <chrono>
#include <string>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/server/api.h"
#include "cspace/server/json_codec.h"

namespace cspace::server::internal {

// Validates polygon `input` (its pointer is pointers[input]); throws a 422
// invalid-geometry problem naming the ring and vertex.
geometry::PolygonWithHoles ValidOrThrow(const geometry::PolygonWithHoles& polygon, int input,
                                        const std::vector<std::string>& pointers);

// Maps a failed computation: kCancelled -> 503 timeout, kLimitExceeded ->
// 422 limit-exceeded, anything else -> 422 invalid-geometry.
[[noreturn]] void ThrowComputationError(const geometry::Error& error,
                                        const std::vector<std::string>& pointers);

// The request's deadline from its optional "timeout_ms" member.
geometry::Deadline ReadDeadline(ObjectReader& reader, const ApiLimits& limits);

// Throws 422 when the request holds more vertices than the limit.
void CheckRequestVertices(std::size_t vertices, const ApiLimits& limits);

// Milliseconds since start.
double ElapsedMs(std::chrono::steady_clock::time_point start);

}  // namespace cspace::server::internal
