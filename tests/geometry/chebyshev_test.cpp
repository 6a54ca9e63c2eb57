// Chebyshev approximation and the §5.2 linear sum (chebyshev.h), against
// closed forms and Wang (2009) Example 2's printed numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cspace/geometry/chebyshev.h"

namespace cspace::geometry {
namespace {

// Six significant digits: |a - b| below half a unit of the sixth digit of b.
void ExpectSixDigits(double a, double b) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(b))) - 5);
  EXPECT_LE(std::abs(a - b), 0.5 * unit) << a << " vs " << b;
}

TEST(Chebyshev, ReproducesPolynomialsAndBesselCoefficients) {
  const auto c = ChebyshevCoefficients([](double x) { return 3 * x * x * x - x + 2; }, 0, 2, 3);
  const auto p = ChebyshevToPower(c, 0, 2);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0], 2, 1e-12);
  EXPECT_NEAR(p[1], -1, 1e-12);
  EXPECT_NEAR(p[2], 0, 1e-12);
  EXPECT_NEAR(p[3], 3, 1e-12);
  // sin(pi t / 2) = 2 sum (-1)^k J_{2k+1}(pi / 2) T_{2k+1}(t): c_1 = 2 J_1(pi / 2).
  const auto s =
      ChebyshevCoefficients([](double t) { return std::sin(std::numbers::pi * t / 2); }, -1, 1, 3);
  EXPECT_NEAR(s[0], 0, 1e-15);
  EXPECT_NEAR(s[1], 2 * 0.5668240889058739, 1e-13);
}

// Example 2: P surface and the micelle 4 - 3 (cos + cos + cos) on
// [-0.5, 0]^3: the linear approximations 3.400945 + 4.534593 (x1 + y1 + z1)
// and -6.202834 - 13.603778 (x2 + y2 + z2), and the plane of the sum,
// 337.342041 + 279.728110 (x + y + z) = 0, to six significant digits.
TEST(Chebyshev, WangExample2) {
  const Box3 domain{{-0.5, -0.5, -0.5}, {0, 0, 0}};
  const auto P = ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kP, 1, 0, 0));
  const auto micelle =
      ImplicitSolid::Periodic(PeriodicFamilyTerms(PeriodicFamily::kMicelle, 1, 4, 3));
  const LinearForm psi1 = LinearChebyshev(P, domain), psi2 = LinearChebyshev(micelle, domain);
  ExpectSixDigits(psi1.constant, 3.400945);
  for (const double g : {psi1.gradient.x, psi1.gradient.y, psi1.gradient.z}) {
    ExpectSixDigits(g, 4.534593);
  }
  ExpectSixDigits(psi2.constant, -6.202834);
  for (const double g : {psi2.gradient.x, psi2.gradient.y, psi2.gradient.z}) {
    ExpectSixDigits(g, -13.603778);
  }
  const auto plane = LinearVolumeTranslationPlane(psi1, psi2);
  ASSERT_TRUE(plane.ok()) << plane.error().message;
  // The gradients are opposed (psi2's is -3 times psi1's): the two half-spaces
  // sum to all of space, and the plane is where eq. 5.4's constraints meet.
  EXPECT_EQ(plane.value().kind, LinearSumPlane::Kind::kOpposed);
  const LinearForm& f = plane.value().plane;
  EXPECT_NEAR(f.gradient.x, f.gradient.y, 1e-12 * std::abs(f.gradient.x));
  // The same plane as the seed's, which is ours times a constant.
  ExpectSixDigits(f.constant / f.gradient.x, 337.342041 / 279.728110);
}

// Example 1's offset map for r = 0.01 where sin(2 pi x1) >= 0:
// acos(X) / (2 pi) - r 2 pi sqrt(1 - X^2).
double OffsetMap(double X) {
  const double r = 0.01;
  return std::acos(X) / (2 * std::numbers::pi) - r * 2 * std::numbers::pi * std::sqrt(1 - X * X);
}

void ExpectPrinted(const std::vector<double>& p, const std::vector<double>& printed) {
  ASSERT_EQ(p.size(), printed.size());
  for (std::size_t k = 0; k < p.size(); ++k) ExpectSixDigits(p[k], printed[k]);
}

// Example 1's cubic (eq. 4.12) and Fig. 5's cubic and quartic. The seed
// names their domains by x1 (0 <= x1 <= 0.25, 0.5), but its coefficients are
// the Chebyshev approximations on those same intervals of X = cos(2 pi x1):
// X in [0, 0.25] and [0, 0.5], which these reproduce to every printed digit
// (on X in [0, 1], which x1 in [0, 0.25] gives, the cubic's X^3 coefficient
// is -0.157, not -0.0246).
TEST(Chebyshev, WangExample1Approximations) {
  const auto power = [](double b, int degree) {
    return ChebyshevToPower(ChebyshevCoefficients(OffsetMap, 0, b, degree), 0, b);
  };
  ExpectPrinted(power(0.25, 3), {0.187168, -0.159148, 0.0312159, -0.0245896});
  ExpectPrinted(power(0.5, 3), {0.187171, -0.159319, 0.0325528, -0.0271349});
  ExpectPrinted(power(0.5, 4), {0.187167, -0.159060, 0.0299628, -0.0188471, -0.00828778});
}

TEST(Chebyshev, CrossingGradientsAreTheDegenerateCase) {
  const LinearForm a{1, {1, 0, 0}}, b{2, {0, 1, 0}};
  const auto r = LinearVolumeTranslationPlane(a, b);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kZeroVolume);
  const auto same = LinearVolumeTranslationPlane(a, {2, {3, 0, 0}});
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.value().kind, LinearSumPlane::Kind::kHalfSpace);
  // {x <= -1} (+) {3 x2 <= -2}: x <= -1 - 2/3, i.e. 5 + 3 x <= 0.
  EXPECT_DOUBLE_EQ(same.value().plane.constant, 5);
  EXPECT_DOUBLE_EQ(same.value().plane.gradient.x, 3);
}

}  // namespace
}  // namespace cspace::geometry
