#include "route_support.h"

#include <chrono>

#include "cspace/geometry/validate_2d.h"

namespace cspace::server::internal {

geometry::PolygonWithHoles ValidOrThrow(const geometry::PolygonWithHoles& polygon, int input,
                                        const std::vector<std::string>& pointers) {
  auto valid = geometry::ValidatePolygon(polygon, input);
  if (!valid.ok()) throw GeometryProblem(valid.error(), pointers);
  return std::move(valid).value();
}

void ThrowComputationError(const geometry::Error& error, const std::vector<std::string>& pointers) {
  if (error.status == geometry::Status::kCancelled) {
    throw Problem(503, "timeout", "Deadline exceeded", error.message, {}, "timeout");
  }
  if (error.status == geometry::Status::kLimitExceeded) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit", error.message, {},
                  "arrangement_too_large");
  }
  throw GeometryProblem(error, pointers);
}

geometry::Deadline ReadDeadline(ObjectReader& reader, const ApiLimits& limits) {
  double ms = limits.default_timeout_ms;
  if (const Json* t = reader.Optional("timeout_ms")) {
    ms = DecodeNumber(*t, "/timeout_ms");
    if (ms <= 0 || ms > limits.max_timeout_ms) {
      throw SchemaViolation("/timeout_ms",
                            "timeout_ms must be in (0, " +
                                std::to_string(static_cast<long>(limits.max_timeout_ms)) + "]");
    }
  }
  return geometry::Deadline::In(std::chrono::milliseconds(static_cast<long>(ms)))
      .WithCancel(limits.cancel);
}

void CheckRequestVertices(std::size_t vertices, const ApiLimits& limits) {
  if (vertices > limits.max_vertices_per_request) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the request has " + std::to_string(vertices) + " vertices; the limit is " +
                      std::to_string(limits.max_vertices_per_request),
                  {{"", "too many vertices in the request"}}, "too_many_vertices");
  }
}

double ElapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace cspace::server::internal
