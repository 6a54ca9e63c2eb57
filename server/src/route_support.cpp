#include "route_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "cspace/geometry/helper_threads.h"
#include "cspace/geometry/validate_2d.h"
#include "cspace/server/base64.h"
#include "json_document.h"

namespace cspace::server::internal {

geometry::PolygonWithHoles ValidOrThrow(const geometry::PolygonWithHoles& polygon, int input,
                                        const std::vector<std::string>& pointers,
                                        RequestTimes* times) {
  const auto t0 = std::chrono::steady_clock::now();
  auto valid = geometry::ValidatePolygon(polygon, input);
  if (times) times->validate_ms += ElapsedMs(t0);
  if (!valid.ok()) throw GeometryProblem(valid.error(), pointers);
  return std::move(valid).value();
}

std::vector<geometry::Polytope3> ValidBody3OrThrow(const Body3Input& body, RequestTimes* times) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<geometry::Polytope3> valid = server::ValidBody3OrThrow(body);
  if (times) times->validate_ms += ElapsedMs(t0);
  return valid;
}

std::pair<std::vector<geometry::Polytope3>, std::vector<geometry::Polytope3>> ValidBodies3OrThrow(
    const Body3Input& a, const Body3Input& b, RequestTimes* times) {
  const auto t0 = std::chrono::steady_clock::now();
  auto large = [](const Body3Input& body) {
    std::size_t hull_points = 0;
    for (const Body3Input::Part& part : body.parts) {
      if (!part.faces_given) hull_points += part.polytope.vertices.size();
    }
    return hull_points >= 500;
  };
  std::pair<std::vector<geometry::Polytope3>, std::vector<geometry::Polytope3>> out;
  if (large(a) && large(b)) {
    geometry::RunPair([&] { out.first = server::ValidBody3OrThrow(a); },
                      [&] { out.second = server::ValidBody3OrThrow(b); });
  } else {
    out.first = server::ValidBody3OrThrow(a);
    out.second = server::ValidBody3OrThrow(b);
  }
  if (times) times->validate_ms += ElapsedMs(t0);
  return out;
}

namespace {
// Points are two or three doubles, as PackPoints reads them.
static_assert(sizeof(geometry::Point2) == 2 * sizeof(double));
static_assert(sizeof(geometry::Point3) == 3 * sizeof(double));

Json PackRing(const geometry::Ring& ring) { return PackPoints(ring.data(), ring.size(), 2); }
}  // namespace

Json EncodePolygonSetPacked(const geometry::PolygonSet& set) {
  Json out = Json::array();
  for (const geometry::PolygonWithHoles& p : set) {
    Json holes = Json::array();
    for (const geometry::Ring& h : p.holes) holes.push_back(PackRing(h));
    out.push_back({{"outer", PackRing(p.outer)}, {"holes", std::move(holes)}});
  }
  return out;
}

Json EncodePolytope3Packed(const geometry::Polytope3& polytope, double volume) {
  return {{"vertices", PackPoints(polytope.vertices.data(), polytope.vertices.size(), 3)},
          {"faces", PackIndexLists(polytope.faces)},
          {"volume", volume}};
}

void ThrowComputationError(const geometry::Error& error, const std::vector<std::string>& pointers) {
  if (error.status == geometry::Status::kCancelled) {
    throw Problem(503, "timeout", "Deadline exceeded", error.message, {}, "timeout");
  }
  if (error.limit == geometry::Limit::kWorkingMemory) {
    // The memory budget was held by other computations for the whole wait.
    throw Problem(503, "overloaded", "Server busy",
                  error.message + ": the memory budget stayed in use; retry later", {},
                  "overloaded");
  }
  const int input = error.locations.empty() ? -1 : error.locations[0].input;
  const bool named = input >= 0 && input < static_cast<int>(pointers.size());
  // A curved shape's errors concern the shape as a whole (its tolerance).
  const bool shape = !error.locations.empty() &&
                     error.locations[0].ring == geometry::Location::kWholeInput && named;
  if (error.status == geometry::Status::kPrecisionExceeded) {
    throw PrecisionProblem(
        named ? pointers[input] : std::string("/reference"), error.message,
        shape ? "the tolerance is too fine for doubles at this magnitude" : kScaleMessage);
  }
  if (error.status == geometry::Status::kLimitExceeded) {
    const char* code = geometry::LimitName(error.limit);
    std::vector<FieldError> fields;
    if (shape) {
      fields.push_back({pointers[input], error.limit == geometry::Limit::kDiskVertices
                                             ? "too many sides for one disk"
                                             : "too many segments at this tolerance"});
    }
    throw Problem(422, "limit-exceeded", "Request exceeds a limit", error.message,
                  std::move(fields), *code != '\0' ? code : "limit_exceeded");
  }
  throw GeometryProblem(error, pointers);
}

void ThrowGridError(const geometry::Error& error, const std::string& whole, const std::string& part,
                    const std::string& message) {
  if (error.status == geometry::Status::kLimitExceeded) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit", error.message,
                  {{whole, "too many cells"}}, geometry::LimitName(error.limit));
  }
  throw Problem(422, "invalid-grid", "Invalid grid", message, {{part, message}});
}

std::string WithLine(const geometry::Error& error) {
  return error.line > 0 ? "line " + std::to_string(error.line) + ": " + error.message
                        : error.message;
}

geometry::Deadline ReadDeadline(ObjectReader& reader, const RequestContext& ctx) {
  const ApiLimits& limits = ctx.limits;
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
      .WithCancel(ctx.cancel());
}

int RequestThreads() {
  // Read once: glibc reads /sys/devices/system/cpu/online on every call.
  static const int threads =
      static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
  return threads;
}

geometry::MinkowskiOptions SumOptions(const RequestContext& ctx, geometry::Deadline deadline) {
  const ApiLimits& limits = ctx.limits;
  geometry::MinkowskiOptions options;
  options.memory = ctx.slot;
  options.deadline = deadline;
  options.max_candidate_pairs = limits.max_candidate_pairs;
  options.max_crossings = limits.max_crossings;
  options.max_convolution_segments = limits.max_convolution_segments;
  // Sums of 2 048+ reduced segments use the cores (a waiting helper thread,
  // RunPair); small ones stay on one.
  options.threads = RequestThreads();
  return options;
}

geometry::Minkowski3Options SumOptions3(const RequestContext& ctx, geometry::Deadline deadline) {
  geometry::Minkowski3Options options;
  options.memory = ctx.slot;
  options.deadline = deadline;
  options.max_overlay_edges = ctx.limits.max_overlay_edges_3d;
  return options;
}

void CheckRequestVertices(std::size_t vertices, const ApiLimits& limits) {
  if (vertices > limits.max_vertices_per_request) {
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the request has " + std::to_string(vertices) + " vertices; the limit is " +
                      std::to_string(limits.max_vertices_per_request),
                  {{"", "too many vertices in the request"}}, "too_many_vertices");
  }
}

Problem PrecisionProblem(const std::string& pointer, const std::string& detail,
                         const char* message) {
  return Problem(422, "limit-exceeded", "Request exceeds a limit", detail, {{pointer, message}},
                 "precision_exceeded");
}

geometry::Box2 ReadBounds2(ObjectReader& reader) {
  ObjectReader bounds(reader.Required("bounds"), "/bounds");
  const geometry::Point2 lo = DecodePoint2(bounds.Required("min"), "/bounds/min");
  const geometry::Point2 hi = DecodePoint2(bounds.Required("max"), "/bounds/max");
  bounds.Finish();
  if (!(hi.x > lo.x && hi.y > lo.y))
    throw SchemaViolation("/bounds", "bounds.max must exceed bounds.min in x and y");
  return {lo.x, lo.y, hi.x, hi.y};
}

std::vector<int> GridDimensions(const std::vector<double>& extents, double cell,
                                const ApiLimits& limits, const std::string& pointer,
                                double layers) {
  std::vector<double> k;
  double cells = layers;
  for (const double extent : extents) {
    k.push_back(std::max(1.0, std::ceil(extent / cell)));  // inf stays inf, NaN -> 1
    cells *= k.back();
  }
  if (!(cells <= static_cast<double>(limits.max_grid_cells))) {
    const std::string count = std::isfinite(cells)
                                  ? std::to_string(static_cast<long long>(std::min(cells, 9.2e18)))
                                  : "too many";
    throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                  "the grid would have " + count + " cells; the limit is " +
                      std::to_string(limits.max_grid_cells),
                  {{pointer, "too many cells for these bounds"}}, "too_many_cells");
  }
  // Each factor is at least 1, so each is at most the product: it fits an int.
  return std::vector<int>(k.begin(), k.end());
}

void ReserveGridMemory(const RequestContext& ctx, double cells, const std::string& pointer) {
  if (ctx.slot == nullptr) return;
  const double bytes = cells * kGridBytesPerCell;
  // The slot's own wait for memory (admission_wait_ms, and the client's disconnect).
  if (ctx.slot->Take(static_cast<std::size_t>(bytes), geometry::Deadline())) return;
  throw Problem(503, "overloaded", "Server busy",
                "the planning grid needs " + std::to_string(static_cast<long long>(bytes / 1e6)) +
                    " MB of working memory and the memory budget stayed in use; retry later",
                {{pointer, "grid too large for the memory free now"}}, "overloaded");
}

double ElapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// "map": {"yaml": the map file's text, "pgm": its image in base64,
// "unknown": "blocked" (default) or "free"}; 422 invalid-grid naming
// prefix/map/yaml or prefix/map/pgm (with the line or byte) when either is
// not valid.
planner::RosMap ReadRosMap(ObjectReader& reader, const RequestContext& ctx,
                           const std::string& prefix) {
  const std::string at = prefix + "/map";
  ObjectReader map_reader(reader.Required("map"), at);
  const Json& yaml = map_reader.Required("yaml");
  const Json& pgm = map_reader.Required("pgm");
  const Json* unknown_json = map_reader.Optional("unknown");
  map_reader.Finish();
  if (!yaml.is_string()) throw SchemaViolation(at + "/yaml", "expected the map file's text");
  if (!pgm.is_string()) throw SchemaViolation(at + "/pgm", "expected the PGM image in base64");
  planner::UnknownCells unknown = planner::UnknownCells::kBlocked;
  if (unknown_json != nullptr) {
    if (*unknown_json == "free") {
      unknown = planner::UnknownCells::kFree;
    } else if (*unknown_json != "blocked") {
      throw SchemaViolation(at + "/unknown", "unknown must be \"blocked\" or \"free\"");
    }
  }
  auto info = planner::ParseRosMapYaml(yaml.get_ref<const std::string&>());
  if (!info.ok()) ThrowGridError(info.error(), at + "/yaml", at + "/yaml", WithLine(info.error()));
  std::size_t bad_at = 0;
  const std::optional<std::string> bytes = Base64Decode(pgm.get_ref<const std::string&>(), &bad_at);
  if (!bytes) {
    throw SchemaViolation(at + "/pgm",
                          "not base64 at character " + std::to_string(bad_at) + " of the image");
  }
  auto image = planner::ParsePgm(*bytes, ctx.limits.max_grid_cells);
  if (!image.ok()) ThrowGridError(image.error(), at + "/pgm", at + "/pgm", WithLine(image.error()));
  return planner::MakeRosMap(image.value(), info.value(), unknown);
}

void CheckDilationWork(double work, std::size_t cells, const std::string& what,
                       const std::string& pointer) {
  if (work <= kMaxDilationWords) return;
  throw Problem(422, "limit-exceeded", "Request exceeds a limit",
                "dilating the grid by the " + what + "'s " + std::to_string(cells) +
                    " cells would take " + std::to_string(static_cast<long long>(work)) +
                    " word operations; the limit is " +
                    std::to_string(static_cast<long long>(kMaxDilationWords)),
                {{pointer, what + " too large for this grid"}}, "too_much_dilation");
}

}  // namespace cspace::server::internal
