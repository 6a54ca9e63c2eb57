#pragma once
// Bekker & Roerdink's method 1 as the independent oracle for 3D convex sums:
// CGAL's convex_hull_3 of all pairwise vertex sums (tests and bench only).

#include <vector>

#include "cspace/geometry/types_3d.h"

namespace cspace::testing {

struct HullOfSums {
  std::vector<geometry::Point3> vertices;  // the hull's vertices (may include points on faces)
  double volume = 0.0;
  double seconds = 0.0;  // the sums and convex_hull_3 (conversion of the result excluded)
};

// exact: sums a_i + b_j exact and hull by the exact kernel (Epeck), for
// degenerate inputs where rounded sums would move coplanar points off their
// faces; otherwise the sums rounded once and the hull with exact predicates
// (Epick), method 1 as a user would run it.
HullOfSums CgalHullOfSums(const std::vector<geometry::Point3>& a,
                          const std::vector<geometry::Point3>& b, bool exact);

// The hull of points by CGAL's convex_hull_3 (Epick, exact predicates),
// exactly coplanar triangles merged into faces and vertices exactly on a
// hull edge dropped: the oracle of geometry::ConvexHull3. Precondition: the
// points span a tetrahedron.
geometry::Polytope3 CgalConvexHull3(const std::vector<geometry::Point3>& points);

}  // namespace cspace::testing

namespace cspace::testing {

// Independent exact oracles for contact with a convex polytope given by its
// triangulated boundary (faces fanned): CGAL do_intersect of each triangle
// with the solid box / the segment, or the box / segment start inside.
bool CgalPolytopeMeetsBox(const geometry::Polytope3& p, const geometry::Point3& lo,
                          const geometry::Point3& hi);
bool CgalPolytopeMeetsSegment(const geometry::Polytope3& p, const geometry::Point3& a,
                              const geometry::Point3& b);

// Whether the closed segment ab meets the closed box: CGAL's do_intersect of
// Segment_3 and Iso_cuboid_3 in the exact kernel (a point: not outside it).
bool CgalSegmentMeetsBox(const geometry::Point3& a, const geometry::Point3& b,
                         const geometry::Box3& box);

}  // namespace cspace::testing
