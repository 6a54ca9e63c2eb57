#pragma once
// Local Chebyshev approximation of implicit solids and the linear form of
// the volume-translation sum: Wang, "Computing Minkowski Sum of Periodic
// Surface Models" (2009), §4.2 (eqs. 4.8-4.10) and §5.2 (Example 2).

#include <functional>
#include <vector>

#include "cspace/geometry/implicit_solid.h"
#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// c_0 .. c_degree of f on [a, b] (eq. 4.10 after mapping [a, b] to [-1, 1]),
// f = c_0 / 2 + sum c_j T_j, by Gauss-Chebyshev quadrature on `nodes` nodes
// (exact for the weight; spectrally accurate for smooth f). a < b,
// 0 <= degree < nodes. O(nodes * degree).
std::vector<double> ChebyshevCoefficients(const std::function<double(double)>& f, double a,
                                          double b, int degree, int nodes = 256);

// The truncated series c (ChebyshevCoefficients on [a, b]) in the power
// basis of x: p[0] + p[1] x + ... + p[n] x^n. O(n^2).
std::vector<double> ChebyshevToPower(const std::vector<double>& c, double a, double b);

// constant + gradient . r.
struct LinearForm {
  double constant = 0.0;
  Point3 gradient;
};

// The degree-1 tensor Chebyshev approximation of psi over the box (§5.2:
// "local linear approximations of psi1 and psi2 based on Chebyshev
// polynomials"): c_000 / 8 + sum_d c_d T_1(t_d), t_d the box mapped to
// [-1, 1], written in x. The box must have lo < hi on every axis.
// O(nodes^3) evaluations of psi.
LinearForm LinearChebyshev(const ImplicitSolid& psi, const Box3& box, int nodes = 32);

// What the §5.2 elimination gives for linear psi1(r1) and psi2(r - r1).
struct LinearSumPlane {
  enum class Kind {
    kHalfSpace,  // gradients point the same way: the sum is {plane <= 0}
    kOpposed,    // opposite half-spaces: the sum fills space; the plane is where the
                 // constraints of eq. 5.4 meet (Wang's Example 2 is this case)
  };
  Kind kind = Kind::kHalfSpace;
  LinearForm plane;  // plane(r) = 0: psi2's constant plus psi1's scaled, psi2's gradient
};

// Eliminates the Lagrange multipliers and r1 from eq. 5.4 with psi1 =
// a1 + g1 . r1 and psi2 = a2 + g2 . (r - r1): the multipliers exist only when
// g2 = s g1, and then psi1 = psi2 = 0 gives (a2 + s a1) + g2 . r = 0.
// Errors: kZeroVolume when a gradient is zero or the two are not parallel
// (relative cross product above 1e-9): no multipliers solve eq. 5.4, the
// degenerate situation of §4 (basis vectors with vanishing cross products
// have no convolution surface). O(1).
Result<LinearSumPlane> LinearVolumeTranslationPlane(const LinearForm& psi1, const LinearForm& psi2);

}  // namespace cspace::geometry
