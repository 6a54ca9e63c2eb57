#pragma once
// Plain value types of 3D geometry. No CGAL here (see types_2d.h).

#include <vector>

namespace cspace::geometry {

struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Point3&, const Point3&) = default;
};

// The closed axis-parallel box [lo, hi].
struct Box3 {
  Point3 lo, hi;
};

// A closed convex polytope as a boundary representation. After
// ConvexHull3 or ValidateConvexPolytope: every face is a strictly convex
// planar polygon listed counter-clockwise seen from outside, no two adjacent
// faces are coplanar, every vertex is a corner of at least three faces, and
// every vertex is used. Indices refer to `vertices`.
struct Polytope3 {
  std::vector<Point3> vertices;
  std::vector<std::vector<int>> faces;
};

}  // namespace cspace::geometry
