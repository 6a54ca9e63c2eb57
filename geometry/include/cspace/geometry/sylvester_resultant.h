#pragma once
// Elimination by resultants of Sylvester matrices, exactly: Wang, "Computing
// Minkowski Sum of Periodic Surface Models" (2009), §4.2, Example 1 (the
// offset of a P surface from the cubic Chebyshev approximations of eq. 4.12).

#include <array>
#include <vector>

#include "cspace/geometry/result.h"
#include "cspace/geometry/types_3d.h"

namespace cspace::geometry {

// coefficient * x^i y^j z^k.
struct Monomial3 {
  int i = 0, j = 0, k = 0;
  double coefficient = 0.0;
};

// A polynomial in x, y, z: distinct exponents, non-zero coefficients.
struct Polynomial3 {
  std::vector<Monomial3> terms;

  double Value(const Point3& p) const;
  // sum |coefficient| |x|^i |y|^j |z|^k: the scale against which Value(p),
  // evaluated in doubles, is rounded (its error is a few ulps of this).
  double Magnitude(const Point3& p) const;
  int Degree() const;  // the largest i + j + k; -1 for the zero polynomial
};

// The most any of EnvelopeResultant's three maps may have: the work grows
// as the sixth power of the degree.
inline constexpr int kMaxEnvelopeDegree = 4;

// The envelope of Example 1 as one implicit polynomial. The surface is
// level + X + Y + Z = 0 in the variables X = cos(2 pi x1), ... of the P
// surface, and the offset maps each variable to a coordinate by a polynomial,
// x = f[0](X), y = f[1](Y), z = f[2](Z) (power basis, lowest first, as
// ChebyshevToPower gives). Returns
//   psi(x, y, z) = Res_Z(Res_Y(f0(-level - Y - Z) - x, f1(Y) - y), f2(Z) - z),
// the recursive resultants of Sylvester matrices the seed describes (X
// eliminated first, through the linear surface). psi vanishes exactly where
// some complex (X, Y, Z) on the surface maps to (x, y, z): every real point
// of the approximated envelope is a zero. Its degree is at most d0 d1 d2 in
// total (d1 d2 in x, d0 d2 in y, d0 d1 in z).
//
// Exact: the doubles are read as the rationals they are, the determinants
// are exact rational elimination at integer nodes, and psi is recovered by
// exact Newton interpolation on a (d1 d2 + 1) x (d0 d2 + 1) x (d0 d1 + 1)
// grid; the only rounding is of psi's final coefficients to doubles (to
// 1 ulp). psi is fixed only up to a constant factor: it is scaled so that its
// largest |coefficient| is 1.
//
// Errors: kNonFiniteCoordinate for a non-finite coefficient or level;
// kZeroVolume for a map of degree 0 (its leading coefficient, the last, must
// be non-zero and it must have at least two), which puts the whole envelope
// in one plane; kLimitExceeded above kMaxEnvelopeDegree.
// O(d^6) determinants of order up to d^2 + d, for degree d maps.
Result<Polynomial3> EnvelopeResultant(const std::array<std::vector<double>, 3>& f, double level);

}  // namespace cspace::geometry
