#pragma once
// The C-space of a polygonal robot translating among polygonal obstacles, as
// a library object: what every 2D use case (the C-space and planning routes,
// stored scenes, benches) builds and every query reads.

#include <cstddef>
#include <vector>

#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/offset_pieces_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

struct Cspace2 {
  // Disjoint C-obstacles: the union over i of obstacles[i] (+) (reference - robot),
  // as polygons with holes. A placement of the reference point is free exactly
  // when it lies outside every one of them (boundaries are contact).
  PolygonSet obstacles;
  std::size_t obstacle_count = 0;  // input obstacles
  // Summed over the obstacles: convolution_segments, intersections, faces.
  MinkowskiStats totals;
  // Of the build's time, how much went to validating the inputs (robot,
  // reflected robot, obstacles), in milliseconds: what a service reports as
  // validation apart from the computation.
  double validate_ms = 0.0;
  // With curved inputs (BuildCurvedCspace2): every C-obstacle contains the
  // exact one and lies within curve_bound <= curve_tolerance (the one asked
  // for) of it. Both 0 with polygons only.
  bool curved = false;
  double curve_bound = 0.0;
  double curve_tolerance = 0.0;
  // When every C-obstacle is the offset of a point or polygon core (a disk
  // robot; a rounded robot among polygons): those shapes, whose union the
  // obstacles contain (ConservativePolygon2::offset), and the magnitude of
  // the scene's coordinates. Empty otherwise.
  std::vector<RoundedShape2> offsets;
  double magnitude = 0.0;
};

// The C-obstacles as rings of lines and exact arcs (OffsetBoundaryPieces
// over cspace.offsets); without offsets, every ring as its polygon's edges
// (line_rings counts them all) with the bound curve_bound; never beyond
// curve_tolerance of the exact C-obstacles. Where a ring fails, the pieces
// again from finer polygons (OffsetUnionPieces from a sixteenth of the
// tolerance). Cost: O(that), and those polygons' when a ring fails.
OffsetPieces CurvedObstacles(const Cspace2& cspace, const MinkowskiOptions& options = {});

// The same from the C-obstacles' own polygons only, without the retries: a
// ring that fails stays its polygon's edges (within curve_tolerance). For
// what must not wait for finer polygons (point queries, pictures). Cost:
// O(E + P), OffsetBoundaryPieces'.
OffsetPieces CurvedObstaclesAsBuilt(const Cspace2& cspace);

// The C-space of `robot` (reference point `reference`) among `obstacles`.
//
// Steps: validate the robot (ValidatePolygon); refuse, with
// kPrecisionExceeded, a scene too far from the origin for the robot's size
// (precision.h) or a reflection that rounding folds; reflect the robot about
// the reference (exact negation, then one rounding per vertex); validate
// each obstacle and sum it with the reflected robot (MinkowskiSum: Lee, Kim &
// Elber §3, convolution with winding-number trimming); union the sums of
// several obstacles (UnionPolygons). Inputs need not be validated; every
// error names its input (RobotInput / ReferenceInput, result.h), ring and
// vertex.
// Cost: the sums' (O(nm) convolution segments each, plus the arrangement) and
// the union's. Errors: the validation statuses, kPrecisionExceeded,
// kCancelled (options.deadline), kLimitExceeded (options' budgets).
Result<Cspace2> BuildCspace2(const std::vector<PolygonWithHoles>& obstacles,
                             const PolygonWithHoles& robot, Point2 reference,
                             const MinkowskiOptions& options = {});

// The C-space of a robot and obstacles that may have round boundaries
// (rounded_shape_2d.h): each curved shape replaced by its ConservativePolygon
// and the result built by BuildCspace2. Exactly:
// C_i = O_i (+) (reference - R) is an offset of core sums,
// (P_i (+) (reference - Q)) (+) D_(r_i + r_R), and the C-obstacle returned
// contains it and lies within curve_bound <= tolerance of it. A disk robot
// (a point core) makes each C-obstacle one shape, obstacle i moved by
// reference - centre with radius r_i + r_R, whose ConservativePolygon (the
// offset curve of a polygon core) has the whole tolerance. A rounded
// polygon robot (core Q, radius r) among obstacles with polygon cores P_i
// (radii r_i) makes each C-obstacle the offset of the core sum,
// (P_i (+) (reference - Q)) (+) D_(r_i + r), again with the whole tolerance;
// a capsule robot (segment a b, radius r) there likewise, its core sums
// P_i (+) S for the segment S from reference - a to reference - b the
// winding >= 1 region of the convolution of P_i's rings with S (exact up to
// one rounding of each vertex, which the margin covers); a curved ring
// robot there is first its
// ConservativeCurvedPolygon (half the tolerance) and then such a rounded
// polygon. Otherwise each curved
// shape is made a polygon and BuildCspace2 sums them: the tolerance goes to
// the robot alone, or the obstacles alone, when only one side is curved,
// and half to each when both are. The rounding margin of each
// conservative polygon is taken at the whole scene's magnitude, so it covers
// the reflection and sum as well (RoundingMargin); the crossing points of
// overlapping C-obstacles are constructions, as in UnionPolygons.
// Preconditions: tolerance > 0. Errors: ConservativePolygon's (naming the
// obstacle or RobotInput) and BuildCspace2's.
// Cost: BuildCspace2's on polygons with a disk polygon's vertices added at
// each convex corner (about pi sqrt(r / 2 tolerance) around a full turn).
Result<Cspace2> BuildCurvedCspace2(const std::vector<RoundedShape2>& obstacles,
                                   const RoundedShape2& robot, Point2 reference, double tolerance,
                                   const MinkowskiOptions& options = {});

// The default tolerance of curved inputs: 1e-6 of the larger side of the
// obstacles' and robot's bounding box (ShapeBox; 1e-6 when that is 0).
double DefaultCurveTolerance(const std::vector<RoundedShape2>& obstacles,
                             const RoundedShape2& robot);

}  // namespace cspace::geometry
