#pragma once
// Internal: the region of winding number >= k of an arrangement of oriented
// segments, as polygons with holes.

#include <optional>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"
#include "segment_arrangement_2d.h"

namespace cspace::geometry::internal {

struct TrimStats {
  std::size_t cycles = 0;       // face boundary cycles of the arrangement
  std::size_t components = 0;   // connected components of the arrangement
  std::size_t exact_tests = 0;  // faces decided by a full-convolution winding number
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
// components and N segments. Errors: kCancelled (the deadline passed).
Result<PolygonSet> TrimByWinding(const Arrangement& arrangement,
                                 const std::vector<OrientedSegment>& segments, int min_winding,
                                 const Deadline& deadline, TrimStats* stats);

// The Minkowski sum from the arrangement of a reduced convolution (segments
// at convex vertices only; Behar & Lien, IROS 2011): the sum's boundary lies
// in it, so every face is wholly inside or outside. A face is inside when it
// lies left of any reduced segment (the left side of e + q, q a convex
// vertex, is locally in the sum). Every other face is decided exactly by the
// winding number of the full convolution `full` at a point just inside it
// (infinitesimally past a boundary vertex along the boundary and to its left,
// evaluated symbolically): >= 1 is inside (MinkowskiSum's precondition on
// holes makes this exact). O(E log E + F (N log N + K)) for F such faces, N
// ring vertices and K full-convolution segments near a face's row.
// Errors: kCancelled.
Result<PolygonSet> TrimReduced(const Arrangement& arrangement,
                               const std::vector<OrientedSegment>& reduced,
                               const FullConvolution& full, const Deadline& deadline,
                               TrimStats* stats);

// The arrangement of `segments` (BuildArrangement, under the options'
// budgets) trimmed to winding >= 1 (TrimByWinding: segments that form closed
// cycles) or, when `full` is given, as a reduced convolution (TrimReduced);
// the arrangement's and the trim's counts are added to stats. Errors:
// BuildArrangement's and the trims'.
Result<PolygonSet> TrimSegments(const std::vector<OrientedSegment>& segments,
                                const FullConvolution* full, const MinkowskiOptions& options,
                                MinkowskiStats* stats);

// Exact winding number of the segments around the point infinitesimally to
// the left of p (p - (eps, 0)), with the ray at height p.y + delta, delta << eps.
int WindingLeftOf(const SumPoint& p, const std::vector<OrientedSegment>& segments);

}  // namespace cspace::geometry::internal
