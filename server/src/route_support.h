#pragma once
// Internal: decoding and error mapping shared by the geometry routes.

#include <chrono>
#include <string>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/precision.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/planner/ros_map.h"
#include "cspace/server/api.h"
#include "cspace/server/json_codec.h"
#include "cspace/server/json_codec_3d.h"
#include "request_context.h"

namespace cspace::server::internal {

// Validates polygon `input` (its pointer is pointers[input]); throws a 422
// invalid-geometry problem naming the ring and vertex. Its time is counted
// in times (when not null) as validate.
geometry::PolygonWithHoles ValidOrThrow(const geometry::PolygonWithHoles& polygon, int input,
                                        const std::vector<std::string>& pointers,
                                        RequestTimes* times);
// ValidBody3OrThrow (json_codec_3d.h), its time counted in times as validate.
std::vector<geometry::Polytope3> ValidBody3OrThrow(const Body3Input& body, RequestTimes* times);
// Both bodies, a's problem first when both have one; b's on a helper thread
// (geometry::RunPair) when both are point sets of 500 or more (a hull of
// 1000 points takes about a millisecond), their wall time counted as
// validate.
std::pair<std::vector<geometry::Polytope3>, std::vector<geometry::Polytope3>> ValidBodies3OrThrow(
    const Body3Input& a, const Body3Input& b, RequestTimes* times);

// EncodePolygonSet and EncodePolytope3 (json_codec.h, json_codec_3d.h) with
// their point lists and faces packed (json_document.h): the same answer once
// written by EncodeDocument, without a tree node per number.
Json EncodePolygonSetPacked(const geometry::PolygonSet& set);
Json EncodePolytope3Packed(const geometry::Polytope3& polytope, double volume);

// Maps a failed computation: kCancelled -> 503 timeout, kPrecisionExceeded ->
// 422 precision_exceeded naming pointers[input], kLimitExceeded -> 422
// limit-exceeded, anything else -> 422 invalid-geometry.
[[noreturn]] void ThrowComputationError(const geometry::Error& error,
                                        const std::vector<std::string>& pointers);

// A map reader's error (ParseMovingAiMap, GridFromRows, ParsePgm,
// ParseRosMapYaml) as a 422: kLimitExceeded is limit-exceeded naming
// `whole` (too many cells), anything else invalid-grid naming `part` with
// `message`.
[[noreturn]] void ThrowGridError(const geometry::Error& error, const std::string& whole,
                                 const std::string& part, const std::string& message);
// The error's message after "line N: " when it names a 1-based line.
std::string WithLine(const geometry::Error& error);

// The request's deadline from its optional "timeout_ms" member, passed as
// well once the request's cancel flag is set.
geometry::Deadline ReadDeadline(ObjectReader& reader, const RequestContext& ctx);

// Threads one request's parallel steps run on: the cores, 1 to 4.
int RequestThreads();

// The sums' options: the request's deadline and the limits' budgets (2D, 3D);
// large 2D sums run on RequestThreads(), and ask the request's admission
// slot for the working memory they learn they need (null slot: granted).
geometry::MinkowskiOptions SumOptions(const RequestContext& ctx, geometry::Deadline deadline);
geometry::Minkowski3Options SumOptions3(const RequestContext& ctx, geometry::Deadline deadline);

// Throws 422 when the request holds more vertices than the limit.
void CheckRequestVertices(std::size_t vertices, const ApiLimits& limits);

// 422 precision_exceeded naming `pointer` with `message`.
inline constexpr const char* kScaleMessage = "coordinates too large for the robot's size";
Problem PrecisionProblem(const std::string& pointer, const std::string& detail,
                         const char* message = kScaleMessage);

// The 2D "bounds": {"min": [x, y], "max": [x, y]} with max above min in x
// and y (422 naming /bounds or its member otherwise).
geometry::Box2 ReadBounds2(ObjectReader& reader);

// Cells along each axis of a planning grid over `extents` at `cell` size:
// ceil(extent / cell), at least 1. Throws 422 too_many_cells (naming
// `pointer`) when the product, times `layers` grids of that size, exceeds
// limits.max_grid_cells; computed in double, so bounds of 1e308 or a cell of
// 1e-300 cannot overflow an int.
std::vector<int> GridDimensions(const std::vector<double>& extents, double cell,
                                const ApiLimits& limits, const std::string& pointer,
                                double layers = 1);

// Working memory of a planning grid per cell: the grid, the search's cost,
// parent and closed arrays and its open list (measured: a 64 M-cell 2D plan
// peaks at 1.67 GB, 26 bytes a cell).
constexpr double kGridBytesPerCell = 26;

// Takes the memory of a `cells`-cell planning grid from the request's
// admission slot, waiting as for a slot; 503 overloaded (naming `pointer`)
// when it does not free in time. Without admission (the CLI) it returns.
void ReserveGridMemory(const RequestContext& ctx, double cells, const std::string& pointer);

// Words of 64 cells a footprint dilation may touch in all (offsets x rows x
// words per row; about 2 s on one core).
constexpr double kMaxDilationWords = 4e9;

// 422 too_much_dilation naming `pointer` when `work` word operations (a
// dilation by `cells` robot cells, the robot called `what`) exceed
// kMaxDilationWords.
void CheckDilationWork(double work, std::size_t cells, const std::string& what,
                       const std::string& pointer);

// Milliseconds since start.
double ElapsedMs(std::chrono::steady_clock::time_point start);

// A ROS map from reader's "map": {"yaml": the map file's text, "pgm": its
// image in base64, "unknown": "blocked" (default) or "free"}; 422
// invalid-grid naming prefix/map/yaml or prefix/map/pgm (with the line or
// byte) when either is not valid.
planner::RosMap ReadRosMap(ObjectReader& reader, const RequestContext& ctx,
                           const std::string& prefix);

}  // namespace cspace::server::internal
