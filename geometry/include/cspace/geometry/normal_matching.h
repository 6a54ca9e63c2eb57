#pragma once
// Minkowski sums of periodic surface models by matching surface normals:
// Wang, "Computing Minkowski Sum of Periodic Surface Models" (2009), §4.1
// (eqs. 4.3-4.7): a point of the sum's boundary with outward normal n is
// r1 + r2 with r1 on psi1 = 0 and r2 on psi2 = 0, both with normal n.

#include <string>
#include <vector>

#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// What §4 says of a pair of models before any point is sought.
struct NormalMatchingCase {
  enum class Kind {
    kGeneral,        // Eq. 4.7 has solutions to look for
    kDegenerate,     // every pair of basis vectors is parallel: eq. 4.7 has no solutions
    kLamellar,       // one model is lamellar (one basis vector) and the sum is lamellar
    kNoConvolution,  // a lamellar model whose basis vector fails §4's necessary condition
  };
  Kind kind = Kind::kGeneral;
  std::string why;  // the condition that decided it, in the seed's terms
};

// Classifies two models by their basis vectors (a, b, c) with mu kappa != 0
// (a constant term has none): §4's degenerate situation (all cross products
// p1 x p2 vanish, e.g. cases (1)-(3)), and its lamellar special cases: M1 =
// M2 = 1 needs p1 x p2 = 0; M1 = 1, M2 = 2 needs p1 . (p2 x p2') = 0; a
// lamellar model's sum with any other, when there is one, is lamellar
// (Remark). Decided exactly on the given doubles' products (no tolerance:
// basis vectors are small integers in practice). O(M1 M2).
NormalMatchingCase ClassifyNormalMatching(const std::vector<PeriodicTerm>& psi1,
                                          const std::vector<PeriodicTerm>& psi2);

// The points of psi = 0 in the box whose normal grad psi (eq. 4.3) points
// along n (positively): Newton's method on psi = 0, t1 . grad psi = 0,
// t2 . grad psi = 0 (t1, t2 spanning n's normal plane), from a lattice of
// seeds_per_axis^3 starts in the box, with the analytic Hessian; a solution
// is kept when it ends in the box (within 1e-9 of its size: roots on its
// faces count), |psi| <= 1e-10 (1 + sum |mu|) and the
// angle between grad psi and n is below 1e-8; solutions closer than 1e-7 of
// the box's size are one. n != 0. O(seeds^3 * iterations * terms).
std::vector<Point3> PointsWithNormal(const std::vector<PeriodicTerm>& psi, const Box3& box,
                                     const Point3& n, int seeds_per_axis = 6);

// The candidate boundary points of (psi1 in box1) (+) (psi2 in box2) with
// outward normal n: every sum r1 + r2 of PointsWithNormal on each, and the
// points themselves. The sum's support point in direction n is the
// candidate of largest n . r when the solids are convex near it; for
// non-convex ones every candidate is a point of the convolution surface
// (§4.1), not necessarily of the sum's boundary. kZeroVolume for a
// degenerate pair (ClassifyNormalMatching), with §4's reason.
struct MatchedNormal {
  std::vector<Point3> on_psi1, on_psi2, sums;
};
Result<MatchedNormal> MatchNormal(const std::vector<PeriodicTerm>& psi1, const Box3& box1,
                                  const std::vector<PeriodicTerm>& psi2, const Box3& box2,
                                  const Point3& n, int seeds_per_axis = 6);

}  // namespace cspace::geometry
