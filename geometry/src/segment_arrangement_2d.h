#pragma once
// Internal: the planar arrangement of a set of oriented segments, exact.

#include <cstddef>
#include <optional>
#include <vector>

#include "convolution_2d.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/working_memory.h"

namespace cspace::geometry::internal {

struct ArrangementEdge {
  int from;  // vertex ids, from < to
  int to;
  int forward;   // input segments covering the edge from -> to
  int backward;  // input segments covering it to -> from
  int segment;   // one input segment containing the edge; its endpoints give the direction
  bool along;    // from->to points the way of that segment
  int weight() const { return forward - backward; }  // winding(left) - winding(right)
};

// How a vertex is known exactly: an input endpoint, or the crossing of two
// input segments.
struct VertexWitness {
  int first = -1;  // -1: the vertex is an input endpoint (its coordinates are exact)
  int second = -1;
};

struct Arrangement {
  std::vector<Point2> vertices;       // rounded to nearest (input endpoints: their rounded sum)
  std::vector<SumPoint> exact_point;  // the exact value, for vertices that are input endpoints
  std::vector<char> exact;            // 1 when the vertex is an input endpoint
  std::vector<VertexWitness> witness;
  std::vector<double> error;  // bound on |rounded - exact| per coordinate
  std::vector<ArrangementEdge> edges;
  std::size_t crossings = 0;  // proper crossings and touchings found
};

struct ArrangementOptions {
  Deadline deadline;
  std::size_t max_candidate_pairs = 200'000'000;
  std::size_t max_crossings = 4'000'000;
  MemoryGrant* memory = nullptr;  // asked for the segments' bytes, then the crossings' in chunks
};

// Splits every segment at every point where it meets another (crossings,
// endpoints on interiors, collinear overlaps) and merges coincident pieces,
// summing their orientations into weights. Every decision is exact: which
// segments meet (orientation predicates on the input doubles), the order of
// points along a segment (filtered, exact fallback in CGAL::Mpzf), and which
// points coincide. Only the coordinates of crossing vertices are rounded.
//
// Broad phase: a uniform grid, each segment entered in the cells its bbox
// meets column by column. O(N + P log P + K log K) for P candidate pairs and
// K split points. Errors: kCancelled; kLimitExceeded with Limit::kCandidatePairs
// beyond max_candidate_pairs, Limit::kCrossings beyond max_crossings,
// Limit::kWorkingMemory when options.memory refuses (about 192 bytes a
// segment and 320 a crossing, asked for 2^16 crossings at a time).
Result<Arrangement> BuildArrangement(const std::vector<OrientedSegment>& segments,
                                     const ArrangementOptions& options);

}  // namespace cspace::geometry::internal
