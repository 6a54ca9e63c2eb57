#pragma once
// Structural checks of a computed convex polytope and its comparison with an
// oracle's vertex set and volume (tests only).

#include <string>
#include <vector>

#include "cspace/geometry/types_3d.h"

namespace cspace::testing {

// Empty when `p` is a closed convex boundary within `tol` (absolute): V - E + F
// = 2 with every edge in two faces in opposite directions, no duplicate
// vertices, every face planar and counter-clockwise seen from outside, every
// vertex on or below every face's plane (checked when V * F <= 1e7).
// Otherwise a description of the first failure.
std::string CheckConvexBoundary(const geometry::Polytope3& p, double tol);

// Empty when every vertex of `ours` is within tol of a vertex of `oracle` and
// every oracle vertex is within tol of one of ours or (when allow_on_boundary)
// within tol of our boundary; otherwise the first mismatch.
std::string CompareVertexSets(const geometry::Polytope3& ours,
                              const std::vector<geometry::Point3>& oracle, double tol,
                              bool allow_on_boundary);

}  // namespace cspace::testing
