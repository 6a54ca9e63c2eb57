#pragma once
// Exact contact tests of a closed convex polytope with points, closed boxes
// and closed segments: the decisions behind conservative voxelization, line of
// sight and path validation among 3D C-obstacles.

#include <array>
#include <vector>

#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

class ConvexObstacle3 {
 public:
  // Precondition: the Polytope3 invariants (ConvexHull3, ValidateConvexPolytope
  // or ConvexMinkowskiSum3 output with its planar faces). O(n) exact predicates.
  explicit ConvexObstacle3(const Polytope3& polytope);

  const Box3& bounds() const { return bounds_; }

  // x in the closed polytope. O(F).
  bool Contains(const Point3& x) const;

  // The closed box and the closed polytope share a point. Separating axis
  // test, complete for a box: the box's axes, the polytope's face normals, and
  // for each axis the silhouette edges' planes along it (edge x axis), each
  // decided by an exact predicate on the extreme corner. O(F + silhouette).
  bool MeetsBox(const Box3& box) const;

  // The closed segment pq and the closed polytope share a point. The facets of
  // P (+) (p - q) have the normals of P's faces and d x e for the edges e of
  // P's silhouette seen along d = q - p, so these are the candidate separating
  // planes (Ericson, Real-Time Collision Detection, §5.2.1 for the box case).
  // O(F + E) exact predicates.
  bool MeetsSegment(const Point3& p, const Point3& q) const;

 private:
  struct Face {
    int v0, v1, v2;           // three corners spanning the plane, counter-clockwise outside
    std::array<int, 3> sign;  // signs of the outward normal's components
  };
  struct Edge {
    int a, b;  // endpoints
    int f, g;  // the faces on either side
    int w;     // a corner of f off the edge
  };
  struct Silhouette {
    int edge;
    int side;  // orientation of the corner w against the projected edge
  };

  std::vector<Point3> v_;
  std::vector<Face> faces_;
  std::vector<Edge> edges_;
  std::array<std::vector<Silhouette>, 3> silhouette_;  // per axis x, y, z
  Box3 bounds_{};
};

// The contact tests of each polytope, in order. O(total size).
std::vector<ConvexObstacle3> ContactTests(const std::vector<Polytope3>& polytopes);

}  // namespace cspace::geometry
