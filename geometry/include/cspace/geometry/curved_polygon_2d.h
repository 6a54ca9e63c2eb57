#pragma once
// Regions bounded by rings of line segments, circular arcs and (rational)
// B-spline curves, and the conservative polygons that planning uses for
// them: a polygon that contains the region and lies within a stated distance
// of it.
//
// A ring's pieces are replaced by polylines on the side away from the
// region, from the convex hull property of Bezier segments (every point of a
// segment with positive weights lies in the hull of its control points):
// walking the hull of a segment's control points counter-clockwise from its
// first to its last point keeps the segment on the left, so a ring with the
// region on its left (outer ring counter-clockwise, holes clockwise) grows
// by that walk. Segments are halved until the walk lies within the bound of
// the segment (Lee, Kim & Elber, "Polynomial/Rational Approximation of
// Minkowski Sum Boundary Curves", §6: trimming over polygonal
// approximations; here the approximation is one-sided).

#include <cstddef>
#include <vector>

#include "cspace/geometry/bspline_2d.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_2d.h"

namespace cspace::geometry {

struct CurvePiece {
  enum class Kind { kLine, kArc, kBSpline };
  Kind kind = Kind::kLine;
  Point2 a, b;          // kLine: from a to b
  Point2 center;        // kArc: about center, radius, from angle start by sweep
  double radius = 0.0;  //   (radians; counter-clockwise when sweep > 0),
  double start = 0.0;   //   0 < |sweep| <= 2 pi
  double sweep = 0.0;
  BSpline2 spline;  // kBSpline
};

// Pieces in order, each starting where the previous ends (the last where the
// first starts), up to a gap that a straight segment closes (see
// ValidateCurvedPolygon).
using CurvedRing = std::vector<CurvePiece>;

struct CurvedPolygon2 {
  CurvedRing outer;
  std::vector<CurvedRing> holes;
};

inline CurvePiece LinePiece(Point2 a, Point2 b) {
  CurvePiece p;
  p.kind = CurvePiece::Kind::kLine;
  p.a = a, p.b = b;
  return p;
}
inline CurvePiece ArcPiece(Point2 center, double radius, double start, double sweep) {
  CurvePiece p;
  p.kind = CurvePiece::Kind::kArc;
  p.center = center, p.radius = radius, p.start = start, p.sweep = sweep;
  return p;
}
inline CurvePiece SplinePiece(BSpline2 spline) {
  CurvePiece p;
  p.kind = CurvePiece::Kind::kBSpline;
  p.spline = std::move(spline);
  return p;
}

// The pieces checked, each error naming input_id, the ring
// (Location::kOuterRing or the hole) and the piece (Location::vertex): a line
// of two distinct finite points; an arc with finite centre and angles, radius
// above 0, 0 < |sweep| <= 2 pi; a valid B-spline (ValidateBSpline: the
// message names the control point); every number within kMaxCoordinate
// (arcs: |centre| + radius); at least one piece a ring; and consecutive
// pieces joined: a piece's end within 1e-9 x (1 + the ring's magnitude) of
// the next one's start (kMalformedText names the later piece). O(n).
Result<CurvedPolygon2> ValidateCurvedPolygon(const CurvedPolygon2& polygon, int input_id);

// Where a piece starts and ends (an arc's ends from its angles). O(1).
Point2 PieceStart(const CurvePiece& piece);
Point2 PieceEnd(const CurvePiece& piece);

// A polygon's ring as line pieces, vertex i to vertex i + 1. O(n).
CurvedRing LineRing(const Ring& ring);

// A piece as Bezier segments in its own direction: a line as one degree-1
// segment, an arc as rational quadratics of at most pi/2 each
// (CircularArc), a B-spline as BezierSegments. O(n d^2).
std::vector<Bezier2> PieceSegments(const CurvePiece& piece);

struct ConservativeCurved {
  PolygonWithHoles polygon;  // contains the region up to `margin`; valid (ValidatePolygon)
  double bound = 0.0;        // every point of the polygon within bound of the region
  // The rounding of the construction (de Casteljau, knot insertion, cos and
  // sin of arcs) may leave points of the region up to `margin` outside the
  // polygon: the polygon grown by a disk of radius margin contains it.
  double margin = 0.0;
  // For each polygon ring (outer, then holes) and vertex: the piece it came from.
  std::vector<std::vector<int>> piece_of_vertex;
};

// The polygon of a valid curved polygon (ValidateCurvedPolygon) at
// `tolerance` > 0: each ring oriented with the region on its left (reversed
// when its polyline's area says so), each Bezier segment halved until the
// counter-clockwise walk of its control points' hull from its first point to
// its last has its points within tolerance of the segment, a segment's ends
// being hull vertices. The walk's bound is w, the largest distance of a
// control point from the chord, when all control points lie on one side of
// the chord (the curve then separates the walk from the chord inside the
// hull), else 2 w (the walk is within w of the chord, and every chord point
// within w of the segment, which crosses the chord's normal there). A walk
// vertex on the region's side of its neighbours' line and within tolerance
// x 2^-30 (or 64 ulps) of it is dropped, never two in a row, its height
// added to the bound (the tangent points between hull vertices: about half
// the vertices). The sub-segments are cut from the segment itself (two de
// Casteljau passes), so each control point carries a fixed rounding however
// deep the halving: margin = (8 d + 16) x 2^-52 x magnitude x (largest /
// smallest weight), magnitude at least the polygon's. The polylines joined
// form a polygon with holes, validated; errors then name the pieces of the
// vertices that ValidatePolygon names ("at this tolerance").
// Errors: kLimitExceeded (Limit::kConvolutionSegments: the vertices feed
// the offset curve and the convolution) past max_vertices;
// kPrecisionExceeded when a segment does not settle by 2^-40 of its
// parameter; ValidatePolygon's. Cost: O(n d^2) for the n sub-segments made,
// about sqrt(length x curvature / tolerance) a segment since w shrinks with
// the square of the parameter step, and the validation's O(n log n).
Result<ConservativeCurved> ConservativeCurvedPolygon(const CurvedPolygon2& polygon,
                                                     double tolerance, double magnitude,
                                                     std::size_t max_vertices, int input_id);

// Moved by t (rounded once a coordinate); reflected through the origin
// (exact: a point reflection is a rotation, rings keep their orientation);
// turned by the angle with cosine c and sine s about `about` (rounded). O(n).
CurvedPolygon2 TranslatedCurved(const CurvedPolygon2& polygon, Vector2 t);
CurvedPolygon2 NegatedCurved(const CurvedPolygon2& polygon);
CurvedPolygon2 TurnedCurved(const CurvedPolygon2& polygon, Point2 about, double c, double s);

// A box containing the region: the control points' (B-splines, the hull
// property) and each arc's centre +- radius. O(n).
Box2 CurvedBox(const CurvedPolygon2& polygon);
// Control points (and arc centres plus radii) of all rings, in order: a
// set whose hull contains the region. O(n).
std::vector<Point2> CurvedHullPoints(const CurvedPolygon2& polygon);
// The number of pieces' control points (a line 2, an arc 3 per quarter). O(n).
std::size_t CurvedControlPoints(const CurvedPolygon2& polygon);

}  // namespace cspace::geometry
