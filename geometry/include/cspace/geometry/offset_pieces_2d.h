#pragma once
// The boundary of a union of offsets (polygons or points grown by disks) as
// line segments and exact circular arcs, from the conservative polygon of
// the union.
//
// By Lee, Kim & Elber's convolution rules for a polygon and a circle
// (§3.3.2), the boundary of P (+) D_r is made of P's edges moved out by r
// and arcs of radius r about P's convex vertices; ConservativePolygon
// replaces the arcs by tangent polylines and trims the curve by winding
// numbers (§3, §6). That polygon gives the order of the pieces on every
// boundary ring; here each of its edges is matched to the edge or vertex it
// comes from, the runs of one source become one line or arc, and the joints
// are the exact curves' crossings near the polygon's. The result is then
// certified piece by piece: a ring is kept only if every piece stays at
// least the exact radius (plus a slack above the rounding of the test) from
// every core, so no point of it lies inside the exact union; otherwise that
// ring is given as the polygon's own edges.

#include <cstddef>
#include <vector>

#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

struct OffsetPieces {
  // One per polygon of the conservative union, in its order; rings of line
  // and arc pieces (arcs counter-clockwise about their centre), the region
  // on their left.
  std::vector<CurvedPolygon2> polygons;
  // Every point of the pieces' region lies within `bound` of the exact
  // union, and the region contains it: about 2^-43 of the magnitude where
  // every ring is certified and on the exact boundary; more where a line
  // runs past its edge (wide_rings), the polygon's bound where a ring is
  // not certified.
  double bound = 0.0;
  std::size_t line_rings = 0;  // rings given as the polygon's edges
  // Certified rings with a line past its edge's end: where the polygon is
  // coarser than a feature of the exact boundary (a dip between two arcs
  // shallower than its bound) the pieces follow the polygon's line across
  // it, and the ring is within how far the line runs past its edge's end
  // (a point that far past lies within that of the end's offset).
  std::size_t wide_rings = 0;
  std::size_t arcs = 0;
  std::size_t lines = 0;
};

// The union of `offsets` (validated shapes with a point or polygon core, each
// its core grown by its radius > 0; holes filled as ConservativePolygon
// fills them) as rings of lines and arcs, from `around`: a polygon set that
// contains the union and lies within `around_bound` of it, whose rings run
// on the offsets' edges and on tangents of their arcs (what
// ConservativePolygon and UnionPolygons make of them). `magnitude` bounds
// every coordinate. Arcs are drawn at the exact radius plus 2^-44 of the
// magnitude, lines at that distance from their edges; crossings are computed
// in doubles, and the certificate (the distance from every piece to every
// core near it at least the exact radius plus 2^-46 of the magnitude, in
// doubles whose rounding is far below that slack) is what makes the rings
// contain the union. A ring whose edges do not all match a source, whose
// crossings do not exist or run backwards, or that fails the certificate is
// given as line pieces along `around`'s ring, and so is a wide ring (a line
// past its edge's end) that would be farther than max(max_bound,
// around_bound) from the union.
// Cost: O(E + P) for E edges of `around` and P pieces, times the number of
// cores' edges near each (a bucket grid).
OffsetPieces OffsetBoundaryPieces(const std::vector<RoundedShape2>& offsets,
                                  const PolygonSet& around, double around_bound, double magnitude,
                                  double max_bound = 0);

// The union of `offsets` (as for OffsetBoundaryPieces) as rings of lines and
// arcs within `tolerance` of it: their conservative polygons
// (ConservativePolygon) at `coarse` (any tolerance above 0; the pieces'
// bound does not depend on it where the rings are certified), united
// (UnionPolygons), then OffsetBoundaryPieces; while a ring is left as the
// polygon's edges, again at a sixteenth of the polygon's tolerance, down to
// tolerance / 256, keeping the answer with the fewest such rings among
// those within the tolerance. Errors:
// ConservativePolygon's and UnionPolygons'. Cost: theirs, a few times.
Result<OffsetPieces> OffsetUnionPieces(const std::vector<RoundedShape2>& offsets, double tolerance,
                                       double coarse, double magnitude,
                                       const MinkowskiOptions& options = {});

// Signed area of a ring of line and arc pieces (the shoelace sum of its
// joints plus each arc's circular segment). O(n).
double CurvedRingArea(const CurvedRing& ring);

}  // namespace cspace::geometry
