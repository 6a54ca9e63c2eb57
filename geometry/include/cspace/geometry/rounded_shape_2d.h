#pragma once
// Shapes with round boundaries: a core (a point, a segment or a polygon with
// holes) grown by a disk. A disk is a point core, a capsule a segment core,
// a rounded polygon a polygon core; a radius of 0 leaves the core (a polygon
// core with radius 0 is the polygon itself).
//
// The family is closed under Minkowski sums: (A (+) D_r) (+) (B (+) D_s) is
// (A (+) B) (+) D_(r + s); its boundary is the offset of A (+) B, line
// segments and circular arcs (Lee, Kim & Elber, "Polynomial/Rational
// Approximation of Minkowski Sum Boundary Curves", §3.3: the winding-number
// theory applies to offsets when O2 is a circle at the origin).
//
// What planning uses is a conservative polygon: one that contains the shape
// and lies within a stated distance of it. A polygon core is offset by the
// seed's convolution rules for a polygon and a circle (§3.3.2): edges moved
// out along their normals by the radius (exactly, up to rounding covered by
// a margin), arcs at convex vertices replaced by polylines on the circle's
// tangents, and the curve trimmed by winding numbers (§3, §6) as
// MinkowskiSum trims a convolution. A point or segment core is grown by a
// regular polygon circumscribed about the disk, checked exactly. The
// piecewise-linear approximation of the circle is the conventional one the
// seed paper starts from (its §2, "Conventional convolution curve
// approximation methods use piecewise linear approximations");
// circumscribing instead of inscribing makes the result contain the exact
// sum rather than lie inside it.

#include <cstddef>

#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

// Radii above this are refused (kCoordinateTooLarge): the exact containment
// test squares products of coordinates, and a disk this large is not a robot.
inline constexpr double kMaxRadius = 1e60;

struct RoundedShape2 {
  // kCurved: a region bounded by rings of lines, arcs and B-splines
  // (curved_polygon_2d.h).
  enum class Core { kPoint, kSegment, kPolygon, kCurved };
  Core core = Core::kPolygon;
  PolygonWithHoles polygon;    // the core, when kPolygon
  Point2 a, b;                 // the core point (a) or segment (a to b)
  double radius = 0.0;         // >= 0
  CurvedPolygon2 curved_core;  // the core, when kCurved
  // Whether the shape has round boundaries: a radius, or a curved core.
  bool curved() const { return radius > 0 || core == Core::kCurved; }
};

inline RoundedShape2 MakeDisk(Point2 center, double radius) {
  return {RoundedShape2::Core::kPoint, {}, center, center, radius, {}};
}
inline RoundedShape2 MakeCapsule(Point2 a, Point2 b, double radius) {
  return {RoundedShape2::Core::kSegment, {}, a, b, radius, {}};
}
inline RoundedShape2 MakeRoundedPolygon(PolygonWithHoles polygon, double radius) {
  return {RoundedShape2::Core::kPolygon, std::move(polygon), {}, {}, radius, {}};
}
inline RoundedShape2 MakeCurvedShape(CurvedPolygon2 core, double radius) {
  RoundedShape2 s;
  s.core = RoundedShape2::Core::kCurved;
  s.curved_core = std::move(core);
  s.radius = radius;
  return s;
}

// The shape checked: radius finite, 0 to kMaxRadius (above 0 for a point or
// segment core: kZeroArea), points finite and within kMaxCoordinate, a
// polygon core valid (ValidatePolygon: its normal form, errors naming its
// rings and vertices). Every error names input_id. O(n log n).
Result<RoundedShape2> ValidateShape(const RoundedShape2& shape, int input_id);

// The shape moved by t, its coordinates rounded once (the shape itself when t
// is 0). O(n).
RoundedShape2 Translated(const RoundedShape2& shape, Vector2 t);

// -shape, exactly (negated coordinates; rings keep their orientation, since
// a point reflection is a rotation). O(n).
RoundedShape2 Negated(const RoundedShape2& shape);

// The boundary of a shape (as ValidateShape leaves it) as rings of pieces,
// the region on their left: a disk as one circle, a capsule as its two sides
// and two half circles, a polygon core's rings as lines, a curved core's
// rings as they are. Precondition: radius 0 for a polygon or curved core (a
// rounded one's boundary is its core's offset, trimmed where the core is
// not convex). O(n).
CurvedPolygon2 ShapeBoundary(const RoundedShape2& shape);

// A convex polygon about the origin that contains the closed disk of radius
// `inner` about the origin (checked exactly), counter-clockwise, symmetric in
// both axes (its vertex count a multiple of 4), every vertex within `outer`
// of the origin.
struct DiskPolygon {
  Ring ring;
  double inner = 0.0;
  double outer = 0.0;  // an upper bound on the largest vertex norm
};

// The polygon circumscribed about the disk of radius `inner` with the fewest
// sides (a multiple of 4, at least 4) whose vertices all lie within `outer`
// of the origin: n >= pi / acos(inner / outer), so about
// pi * sqrt(inner / (2 (outer - inner))) sides.
//
// Every edge's distance from the origin is checked against `inner` exactly
// (squared, in CGAL::Mpzf): the polygon contains the disk whatever the
// rounding of its vertices.
// Preconditions: 0 < inner < outer <= kMaxRadius. O(n).
// Errors: kLimitExceeded (Limit::kDiskVertices) past max_vertices sides;
// kPrecisionExceeded when outer - inner is too small for doubles near inner.
Result<DiskPolygon> CircumscribedDisk(double inner, double outer, std::size_t max_vertices);

struct ConservativePolygon2 {
  PolygonWithHoles polygon;  // contains the shape; valid (ValidatePolygon)
  // Hausdorff distance from the polygon to the shape is at most this: every
  // point of the polygon lies within `bound` of the shape. 0 for a polygon.
  double bound = 0.0;
  std::size_t disk_vertices = 0;  // sides of the circumscribed disk used
  double validate_ms = 0.0;       // of that, validating the shape (ValidateShape)
  // The shape the polygon is an offset of, validated, holes filled as the
  // polygon fills them (OffsetBoundaryPieces' input): a point, segment or
  // polygon core with the shape's radius; radius 0 for a curved core or a
  // radius of 0.
  RoundedShape2 offset;
};

// Distance that covers rounding to doubles near `magnitude` in the steps a
// conservative polygon goes through afterwards: each of the translation or
// sum with the core, the reflection of a robot about its reference and its
// sum with an obstacle moves a vertex by at most half an ulp per coordinate
// (0.71 ulp in all), so 8 ulps cover them with room. magnitude * 2^-49.
double RoundingMargin(double magnitude);

// A polygon containing `shape` within `tolerance` of it, for the disk of
// radius R = shape.radius + RoundingMargin(magnitude). Because a vertex that
// moves by d moves the boundary by at most d, and the winding number of a
// point farther than d from the boundary does not change along the
// straight-line motion, the polygon still contains the shape after the
// later roundings that RoundingMargin covers (and the construction's own,
// about 2 ulps a vertex).
//
// Cores: a curved core (rings of pieces) is first its
// ConservativeCurvedPolygon at half the tolerance, then a polygon core grown
// by the radius plus that polygon's rounding margin with the rest; the
// bounds add. A point or segment gives the convex hull of the rounded vertices of
// its disk polygon (CircumscribedDisk) at each end (exact orientation
// predicates). A polygon core is validated (errors name input_id, its rings
// and vertices); holes with area at most pi outer^2 (outer = shape.radius
// + tolerance - the margin, the bound the disk polygon keeps) are filled (no
// disk of the offset fits in them, so filling adds only points within the
// bound); then every ring's offset curve: edges at distance R, and at a
// convex vertex tangent pieces of the circle of at most 2 pi / n radians (n
// the disk polygon's sides), so every piece lies outside the disk and within
// the disk polygon's outer radius of the vertex; at a reflex vertex the two
// radii through it (Chen & McMains 2005), left out of the reduced curve
// unless the corner's offset edges cross by less than 2^-40 of its
// magnitude (a nearly straight corner, or a radius far below the edges),
// where rounding could part them. Each replacement only raises
// winding numbers, so the winding >= 1 region (built as MinkowskiSum builds
// one: reduced curve, interior pruning by translates of the core by points
// of the disk, exact face tests against the full curve) contains the exact
// offset; it lies within the bound, and is one polygon with holes. A convex
// core's curve is taken as it is when it validates, in O(n). Radius 0: the
// core polygon unchanged (not validated here); a point or segment core
// needs a radius.
//
// `magnitude` bounds |coordinate| of everything the polygon will be used
// with (for a C-space: obstacles, robot and reference); at least the
// shape's own. Preconditions: tolerance > 0.
// Cost: O(n) for a point or segment core with an n-gon disk; for a polygon
// core of k vertices, O(k + n) when convex, else the arrangement of its
// offset curve (about k + n x turning / 2 pi segments, and their crossings).
// Errors: kNonFiniteCoordinate / kCoordinateTooLarge (radius or points),
// kZeroArea (a point or segment core without a radius), kPrecisionExceeded
// (tolerance not above the rounding margin, or a disk too small to keep its
// shape at its distance from the origin), CircumscribedDisk's and
// MinkowskiSum's errors. Every error names input_id.
Result<ConservativePolygon2> ConservativePolygon(const RoundedShape2& shape, double tolerance,
                                                 double magnitude, const MinkowskiOptions& options,
                                                 int input_id);

// The bounding box of the shape: its core's, grown by its radius. O(n).
Box2 ShapeBox(const RoundedShape2& shape);
// The largest |coordinate| of the shape's core plus its radius. O(n).
double ShapeMagnitude(const RoundedShape2& shape);

}  // namespace cspace::geometry
