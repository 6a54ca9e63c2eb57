#pragma once
// Minkowski sums of arbitrary polygons with holes, and C-space obstacles.

#include <cstddef>
#include <vector>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"
#include "cspace/geometry/working_memory.h"

namespace cspace::geometry {

struct MinkowskiOptions {
  Deadline deadline;
  std::size_t max_candidate_pairs = 200'000'000;  // arrangement broad phase; kLimitExceeded beyond
  std::size_t max_crossings = 4'000'000;          // arrangement vertices (about 250 bytes each)
  std::size_t max_convolution_segments = 20'000'000;  // about 32 bytes each
  std::size_t prune_budget = 1'000'000'000;  // grid cell visits spent certifying interior segments
  std::size_t max_disk_vertices = 1 << 16;   // sides of one circumscribed disk (rounded_shape_2d.h)
  // Threads for the interior pruning of 2 048+ reduced segments (a band of
  // 1 024 or more each); the region does not depend on it.
  int threads = 1;
  // Asked for the bytes of offset curves, convolutions and arrangements as
  // their sizes become known; null grants all. Per request, like the deadline.
  MemoryGrant* memory = nullptr;
};

struct MinkowskiStats {
  std::size_t convolution_segments = 0;       // reduced convolution: the arrangement's input
  std::size_t full_convolution_segments = 0;  // full convolution: the exact face tests' input
  std::size_t exact_face_tests = 0;           // faces decided by a full-convolution winding number
  std::size_t pruned_segments = 0;            // reduced segments certified interior and dropped
  std::size_t intersections = 0;              // pairs of segments that meet
  std::size_t vertices = 0;                   // of the arrangement
  std::size_t edges = 0;
  std::size_t faces = 0;         // boundary cycles of the arrangement's faces
  std::size_t filled_holes = 0;  // holes filled because the other summand cannot fit in them
  bool convex_path = false;      // both convex: the O(n + m) merge was used
};

struct MinkowskiSum2 {
  PolygonSet polygons;
  double area = 0.0;
  MinkowskiStats stats;
};

// A (+) B for simple polygons with holes, either or both non-convex.
//
// Method (Lee, Kim & Elber, "Polynomial/Rational Approximation of Minkowski
// Sum Boundary Curves", §3.1-3.3; Guibas, Ramshaw & Stolfi's convolution):
// the sum is the closure of the points of winding number >= 1 with respect
// to the convolution of the boundaries. The arrangement is built from the
// reduced convolution only (Behar & Lien, IROS 2011: segments at convex
// vertices), which contains the boundary: a face left of a reduced segment is
// inside, every other face is decided by the exact winding number of the
// full convolution at a point just inside it. Holes follow Baram, Fogel,
// Halperin, Hemmer & Morr (ESA 2015): a hole that cannot contain the other
// summand is filled first; here "cannot" is decided by area (a hole no larger
// than the other summand's filled outer ring, with a margin of 1e-9 relative
// for rounding, which can only over-approximate). With every remaining hole
// able to hold the other summand, the intersection A n (x - B) has no holes,
// so the winding number (its Euler characteristic) counts its components and
// is >= 1 exactly on the sum.
//
// Both convex and without holes: ConvexMinkowskiSum, O(n + m).
//
// Preconditions: a and b from ValidatePolygon. Topology is exact: the
// convolution's vertices a_i + b_j are kept exactly (two doubles each) and
// every decision is an exact predicate. Output vertices are the exact ones
// rounded to nearest; where that collapses a sliver narrower than an ulp the
// ring is dropped (a hole so dropped only grows the sum).
// O(nm) convolution segments in the worst case plus the arrangement.
// Errors: kCancelled (deadline), kLimitExceeded (arrangement too large).
Result<MinkowskiSum2> MinkowskiSum(const PolygonWithHoles& a, const PolygonWithHoles& b,
                                   const MinkowskiOptions& options = {});

// The points of winding number >= 1 with respect to closed polygonal cycles
// (each a ring, its closing edge implied; any orientation, self-crossing and
// overlapping allowed), as disjoint polygons with holes. Same exactness as
// MinkowskiSum: an arrangement of the cycles' edges, every face decided by
// its exact winding number. O((n + k) log n) for n edges and k crossings.
Result<PolygonSet> WindingRegion(const std::vector<Ring>& cycles,
                                 const MinkowskiOptions& options = {});

// The union of polygon sets, as disjoint polygons with holes: the winding >= 1
// region of all their rings (outer counter-clockwise, holes clockwise). Same
// exactness as MinkowskiSum.
Result<PolygonSet> UnionPolygons(const std::vector<PolygonWithHoles>& polygons,
                                 const MinkowskiOptions& options = {});

}  // namespace cspace::geometry
