#pragma once
// Errors are values across module boundaries: geometry and planner functions
// return Result<T> and never throw through their public API.

#include <cstddef>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace cspace::geometry {

enum class Status {
  kOk,
  kTooFewVertices,       // a ring has fewer than 3 distinct vertices
  kNonFiniteCoordinate,  // NaN or infinity
  kCoordinateTooLarge,   // |coordinate| above kMaxCoordinate
  kZeroArea,             // all vertices of a ring are collinear
  kSelfIntersection,     // two edges of one ring meet
  kHoleNotInside,        // a hole touches or leaves the outer ring
  kHolesIntersect,       // two holes touch, cross or nest
  kNotConvex,            // a convex-only function got a non-convex polygon
  kLimitExceeded,        // input larger than the caller's limit
  kCancelled,            // the caller's deadline passed
  kZeroVolume,           // a 3D body whose points are all coplanar
  kNotClosed,            // a 3D boundary with an open or doubled edge, or not one sphere
  kNonPlanarFace,        // a face whose vertices are not coplanar
  kWrongOrientation,     // a face listed clockwise seen from outside
  kPrecisionExceeded,    // coordinates too large for the robot's size: doubles there are too coarse
  kMalformedText,  // a text format (a Moving AI map or scenario file, grid rows) that does not
                   // parse
};

// Short stable identifier of a status, e.g. "self_intersection".
const char* StatusName(Status status);

// Which budget a kLimitExceeded error ran out of: each has its own reason, so a
// client learns which option or input to change.
enum class Limit {
  kNone,
  kCandidatePairs,       // 2D arrangement broad phase (MinkowskiOptions::max_candidate_pairs)
  kCrossings,            // 2D arrangement vertices (MinkowskiOptions::max_crossings)
  kConvolutionSegments,  // 2D convolution (MinkowskiOptions::max_convolution_segments)
  kOverlayEdges3d,       // 3D slope-diagram overlay (Minkowski3Options::max_overlay_edges)
  kGridCells,            // cells of a planning grid (planner: the caller's max_cells)
  kDiskVertices,   // sides of a disk's circumscribed polygon (MinkowskiOptions::max_disk_vertices)
  kWorkingMemory,  // memory the caller's grant refused (MinkowskiOptions::memory, working_memory.h)
};

// Short stable identifier of a limit, e.g. "too_many_crossings"; "" for kNone.
const char* LimitName(Limit limit);

// Where in the input an error lies. input picks the polygon (or 3D body); ring == kOuterRing for
// the outer ring, otherwise the hole index (in 3D: the face index, -1 for none); vertex is the
// index in the caller's input ring (before duplicate vertices were removed); -1 when the whole ring
// is meant.
struct Location {
  static constexpr int kOuterRing = -1;
  static constexpr int kWholeInput = -2;  // ring: the input as a whole (a disk's radius, say)
  int input = 0;                          // which input polygon: 0 or 1 for a binary operation
  int ring = kOuterRing;
  int vertex = -1;
  friend bool operator==(const Location&, const Location&) = default;
};

// How the C-space builders (BuildCspace2, BuildCspace3) and the scale check
// number their inputs in Location::input: obstacle i is input i, the robot
// input n = obstacle_count, the reference n + 1.
inline int RobotInput(std::size_t obstacle_count) { return static_cast<int>(obstacle_count); }
inline int ReferenceInput(std::size_t obstacle_count) {
  return static_cast<int>(obstacle_count) + 1;
}

struct Error {
  Status status = Status::kOk;
  std::string message;
  std::vector<Location> locations;
  Limit limit = Limit::kNone;  // with kLimitExceeded: the budget exceeded
  int line = 0;                // with kMalformedText: the line (as the parser documents it)
};

template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return state_.index() == 0; }
  const T& value() const& { return std::get<0>(state_); }
  T& value() & { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

}  // namespace cspace::geometry
