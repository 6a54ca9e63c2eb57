#pragma once
// Internal: the region of winding number >= k of an arrangement of oriented
// segments, as polygons with holes.

#include <optional>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/types_2d.h"
#include "segment_arrangement_2d.h"

namespace cspace::geometry::internal {

struct TrimStats {
  std::size_t cycles = 0;      // face boundary cycles of the arrangement
  std::size_t components = 0;  // connected components of the arrangement
};

// The closure of {x : winding(x) >= min_winding} where winding counts the
// segments with multiplicity (Guibas, Ramshaw & Stolfi's winding number of
// the convolution; Lee, Kim & Elber §3.3.1). Face windings are exact:
// each connected component is seeded by a ray cast from its leftmost vertex
// (an input endpoint, so the cast uses exact orientation predicates on input
// doubles) and propagated across edges by their weights. Output rings follow
// the region boundary with the region on their left (outer rings
// counter-clockwise, holes clockwise), collinear vertices merged (exactly:
// by the directions of the supporting input segments); each hole is put in
// the smallest outer ring that contains it. O(E log E + C * N) for E edges, C
// components and N segments. nullopt when the deadline passes.
std::optional<PolygonSet> TrimByWinding(const Arrangement& arrangement,
                                        const std::vector<OrientedSegment>& segments,
                                        int min_winding, const Deadline& deadline,
                                        TrimStats* stats);

// Exact winding number of the segments around the point infinitesimally to
// the left of p (p - (eps, 0)), with the ray at height p.y + delta, delta << eps.
int WindingLeftOf(const Point2& p, const std::vector<OrientedSegment>& segments);

}  // namespace cspace::geometry::internal
