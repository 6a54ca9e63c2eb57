#pragma once
// Plain value types of 2D geometry. No CGAL here: these headers are included
// by every module, and CGAL stays inside geometry/src.

#include <vector>

namespace cspace::geometry {

struct Vector2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vector2&, const Vector2&) = default;
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

inline Point2 operator+(Point2 p, Vector2 v) { return {p.x + v.x, p.y + v.y}; }
inline Vector2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }

// Lexicographic order on (x, y): the order of sweep events.
inline bool LexLess(const Point2& a, const Point2& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// The closed axis-parallel box [x0, x1] x [y0, y1].
struct Box2 {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  friend bool operator==(const Box2&, const Box2&) = default;
};

// A closed ring of vertices; the closing vertex is not repeated.
using Ring = std::vector<Point2>;

// A polygon with holes. After ValidatePolygon: the outer ring is
// counter-clockwise, every hole clockwise, all rings simple and pairwise
// disjoint, every hole strictly inside the outer ring and outside the others.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
  friend bool operator==(const PolygonWithHoles&, const PolygonWithHoles&) = default;
};

// Pairwise interior-disjoint polygons with holes.
using PolygonSet = std::vector<PolygonWithHoles>;

}  // namespace cspace::geometry
