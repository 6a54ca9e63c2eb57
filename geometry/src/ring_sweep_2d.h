#pragma once
// Internal: Shamos-Hoey sweep that finds one forbidden contact among the
// edges of a set of rings, in O(n log n) with exact predicates.

#include <optional>
#include <vector>

#include "cspace/geometry/predicates_2d.h"

namespace cspace::geometry::internal {

// An edge stored with its endpoints in lexicographic order (the sweep's
// view), so the sweep keeps no second copy of the points.
struct RingEdge {
  Point2 left;    // lexicographically smaller endpoint
  Point2 right;   // lexicographically larger endpoint
  int ring;       // caller's ring id
  int index;      // edge index within its ring: from vertex index to index + 1
  int ring_size;  // number of edges of its ring

  static RingEdge Of(const Point2& from, const Point2& to, int ring, int index, int ring_size) {
    return LexLess(from, to) ? RingEdge{from, to, ring, index, ring_size}
                             : RingEdge{to, from, ring, index, ring_size};
  }
};

struct EdgeContact {
  int first;   // index into the edge list
  int second;  // index into the edge list
  SegmentContact contact;
};

// Returns a pair of edges that meet other than two consecutive edges of one
// ring sharing only their common vertex; nullopt when the rings are simple and
// pairwise disjoint. Edges must be non-degenerate. Shamos & Hoey, "Geometric
// intersection problems", FOCS 1976: when any contact exists, the leftmost one
// is between two edges adjacent in the sweep status, so testing every pair
// that becomes adjacent finds one. Working memory: 16 bytes per edge beside
// the edges (two event codes and a status position), plus the status.
std::optional<EdgeContact> FindForbiddenContact(const std::vector<RingEdge>& edges);

}  // namespace cspace::geometry::internal
