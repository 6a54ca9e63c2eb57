// The exact envelope resultant (sylvester_resultant.h): closed forms, and
// Wang (2009) Example 1's cubic offset of the P surface.
#include "cspace/geometry/sylvester_resultant.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <tuple>

namespace cspace::geometry {
namespace {

using Exponents = std::tuple<int, int, int>;

std::map<Exponents, double> Terms(const Polynomial3& p) {
  std::map<Exponents, double> out;
  for (const Monomial3& m : p.terms) out[{m.i, m.j, m.k}] = m.coefficient;
  return out;
}

// psi must be c * expected for one constant c, term by term.
void ExpectProportional(const Polynomial3& psi, const std::map<Exponents, double>& expected) {
  const auto got = Terms(psi);
  ASSERT_EQ(got.size(), expected.size());
  const double c = got.at(expected.begin()->first) / expected.begin()->second;
  for (const auto& [e, v] : expected) {
    ASSERT_TRUE(got.count(e)) << std::get<0>(e) << std::get<1>(e) << std::get<2>(e);
    EXPECT_NEAR(got.at(e), c * v, 1e-15 * std::abs(c * v));
  }
}

TEST(EnvelopeResultant, LinearMapsGiveTheSurfaceItself) {
  // x = X, y = Y, z = Z on 0.5 + X + Y + Z = 0.
  const auto psi = EnvelopeResultant({{{0, 1}, {0, 1}, {0, 1}}}, 0.5);
  ASSERT_TRUE(psi.ok()) << psi.error().message;
  ExpectProportional(psi.value(),
                     {{{0, 0, 0}, 0.5}, {{1, 0, 0}, 1}, {{0, 1, 0}, 1}, {{0, 0, 1}, 1}});
}

TEST(EnvelopeResultant, RecursiveEliminationThroughAQuadraticAndAffineMaps) {
  // x = X^2, y = 2 Y - 1, z = Z + 3 on 1 + X + Y + Z = 0: X = -(1 + Y + Z)
  // with Y = (y + 1) / 2, Z = z - 3, so 4 x = (2 z + y - 3)^2:
  // 4 x - 4 z^2 - y^2 - 9 - 4 y z + 12 z + 6 y = 0.
  const auto psi = EnvelopeResultant({{{0, 0, 1}, {-1, 2}, {3, 1}}}, 1);
  ASSERT_TRUE(psi.ok()) << psi.error().message;
  ExpectProportional(psi.value(), {{{1, 0, 0}, 4},
                                   {{0, 0, 2}, -4},
                                   {{0, 2, 0}, -1},
                                   {{0, 0, 0}, -9},
                                   {{0, 1, 1}, -4},
                                   {{0, 0, 1}, 12},
                                   {{0, 1, 0}, 6}});
}

double Horner(const std::vector<double>& p, double t) {
  double v = 0;
  for (std::size_t k = p.size(); k-- > 0;) v = v * t + p[k];
  return v;
}

// The three complex roots of the cubic p(X) = value, by Durand-Kerner.
std::array<std::complex<double>, 3> CubicRoots(const std::vector<double>& p, double value) {
  using C = std::complex<double>;
  const auto at = [&](C t) {
    C v = 0;
    for (std::size_t k = p.size(); k-- > 0;) v = v * t + (k == 0 ? p[0] - value : p[k]);
    return v / p[3];
  };
  std::array<C, 3> r{C(0.4, 0.9), C(0.4, 0.9) * C(0.4, 0.9),
                     C(0.4, 0.9) * C(0.4, 0.9) * C(0.4, 0.9)};
  for (int iteration = 0; iteration < 500; ++iteration) {
    for (int i = 0; i < 3; ++i) {
      C denominator = 1;
      for (int j = 0; j < 3; ++j) {
        if (j != i) denominator *= r[i] - r[j];
      }
      r[i] -= at(r[i]) / denominator;
    }
  }
  return r;
}

TEST(EnvelopeResultant, WangExample1CubicEnvelopeIsTheProductOverAllRoots) {
  // The cubic of eq. 4.12 as printed (chebyshev_test derives it).
  const std::vector<double> f3{0.187168, -0.159148, 0.0312159, -0.0245896};
  const auto result = EnvelopeResultant({f3, f3, f3}, 0);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const Polynomial3& psi = result.value();
  // Total degree 3 * 3 = 9, and every one of the C(12, 3) = 220 monomials of
  // degree <= 9 is present. (The seed reports 184 monomials; the exact
  // resultant of its system has no zero coefficient.)
  EXPECT_EQ(psi.Degree(), 9);
  EXPECT_EQ(psi.terms.size(), 220u);
  // On the envelope: (f(X), f(Y), f(Z)) with X + Y + Z = 0 is a zero, up to
  // the rounding of a 220-term sum.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 200; ++trial) {
    const double X = u(rng), Y = u(rng);
    const Point3 on{Horner(f3, X), Horner(f3, Y), Horner(f3, -X - Y)};
    EXPECT_LE(std::abs(psi.Value(on)), 1e-12 * psi.Magnitude(on)) << "seed 13, trial " << trial;
  }
  // Everywhere: psi is a constant times the product of X_a + Y_b + Z_c over
  // the 27 triples of complex roots of f(X) = x, f(Y) = y, f(Z) = z, an
  // oracle that shares nothing with the Sylvester matrices.
  std::uniform_real_distribution<double> coordinate(0.0, 0.5);
  double scale = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Point3 p{coordinate(rng), coordinate(rng), coordinate(rng)};
    const auto rx = CubicRoots(f3, p.x), ry = CubicRoots(f3, p.y), rz = CubicRoots(f3, p.z);
    std::complex<double> product = 1;
    for (const auto& a : rx) {
      for (const auto& b : ry) {
        for (const auto& c : rz) product *= a + b + c;
      }
    }
    EXPECT_LE(std::abs(product.imag()), 1e-9 * std::abs(product));
    if (trial == 0) scale = psi.Value(p) / product.real();
    EXPECT_NEAR(psi.Value(p), scale * product.real(), 1e-10 * psi.Magnitude(p))
        << "seed 13, trial " << trial;
  }
}

TEST(EnvelopeResultant, RefusesDegenerateAndOversizedMaps) {
  const std::vector<double> line{0, 1};
  auto r = EnvelopeResultant({{{2}, line, line}}, 0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kZeroVolume);
  r = EnvelopeResultant({{line, {1, 2, 0}, line}}, 0);  // a zero leading coefficient
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kZeroVolume);
  EXPECT_NE(r.error().message.find("f[1]"), std::string::npos);
  r = EnvelopeResultant({{line, line, {0, 0, 0, 0, 0, 1}}}, 0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kLimitExceeded);
  r = EnvelopeResultant({{line, line, {0, std::nan("")}}}, 0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kNonFiniteCoordinate);
  r = EnvelopeResultant({{line, line, line}}, INFINITY);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().status, Status::kNonFiniteCoordinate);
}

}  // namespace
}  // namespace cspace::geometry
