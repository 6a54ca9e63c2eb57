#include "cspace/geometry/sylvester_resultant.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

namespace cspace::geometry {
namespace {

using Rational = mpq_class;
using Poly = std::vector<Rational>;  // coefficients, lowest degree first

// Exact rational Gaussian elimination. O(n^3).
Rational Determinant(std::vector<std::vector<Rational>> m) {
  const std::size_t n = m.size();
  Rational det = 1;
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    while (pivot < n && sgn(m[pivot][col]) == 0) ++pivot;
    if (pivot == n) return 0;
    if (pivot != col) {
      std::swap(m[pivot], m[col]);
      det = -det;
    }
    det *= m[col][col];
    for (std::size_t r = col + 1; r < n; ++r) {
      if (sgn(m[r][col]) == 0) continue;
      const Rational factor = m[r][col] / m[col][col];
      for (std::size_t c = col; c < n; ++c) m[r][c] -= factor * m[col][c];
    }
  }
  return det;
}

// The determinant of the Sylvester matrix of a and b, of formal degrees
// a.size() - 1 and b.size() - 1: deg b shifted rows of a's coefficients over
// deg a rows of b's, highest degree first.
Rational SylvesterResultant(const Poly& a, const Poly& b) {
  const std::size_t m = a.size() - 1, n = b.size() - 1, order = m + n;
  std::vector<std::vector<Rational>> rows(order, std::vector<Rational>(order, 0));
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t k = 0; k <= m; ++k) rows[r][r + k] = a[m - k];
  }
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t k = 0; k <= n; ++k) rows[n + r][r + k] = b[n - k];
  }
  return Determinant(std::move(rows));
}

// The polynomial of degree < values.size() through (t, values[t]) for
// t = 0, 1, ...: Newton's divided differences, then expanded. O(n^2).
Poly InterpolateAtIntegers(std::vector<Rational> values) {
  const std::size_t n = values.size();
  for (std::size_t order = 1; order < n; ++order) {
    for (std::size_t i = n - 1; i >= order; --i) {
      values[i] = (values[i] - values[i - 1]) / Rational(static_cast<long>(order));
    }
  }
  // Horner on the Newton form: p = p * (t - i) + values[i], from the top.
  Poly p(n, 0);
  for (std::size_t i = n; i-- > 0;) {
    Poly next(n, 0);
    for (std::size_t k = 0; k + 1 < n; ++k) next[k + 1] += p[k];
    for (std::size_t k = 0; k < n; ++k) next[k] -= Rational(static_cast<long>(i)) * p[k];
    next[0] += values[i];
    p = std::move(next);
  }
  return p;
}

// f(shift - t) as a polynomial in t. O(deg^2).
Poly ComposeReflected(const Poly& f, const Rational& shift) {
  Poly out(f.size(), 0);
  for (std::size_t k = 0; k < f.size(); ++k) {
    // (shift - t)^k = sum_j C(k, j) shift^(k - j) (-t)^j
    Rational binom = 1;
    for (std::size_t j = 0; j <= k; ++j) {
      Rational power = 1;
      for (std::size_t e = j; e < k; ++e) power *= shift;
      out[j] += (j % 2 == 0 ? 1 : -1) * binom * power * f[k];
      binom = binom * Rational(static_cast<long>(k - j)) / Rational(static_cast<long>(j + 1));
    }
  }
  return out;
}

Poly MinusConstant(Poly f, const Rational& c) {
  f[0] -= c;
  return f;
}

// psi at integer (x, y, z): the inner resultant, a polynomial in Z of formal
// degree d0 d1, is itself recovered from its values at Z = 0 .. d0 d1.
Rational EnvelopeAt(const std::array<Poly, 3>& f, const Rational& level, long x, long y, long z) {
  const std::size_t inner_degree = (f[0].size() - 1) * (f[1].size() - 1);
  std::vector<Rational> inner(inner_degree + 1);
  const Poly f1_minus_y = MinusConstant(f[1], y);
  for (std::size_t zn = 0; zn <= inner_degree; ++zn) {
    const Rational shift = -level - Rational(static_cast<long>(zn));
    inner[zn] = SylvesterResultant(MinusConstant(ComposeReflected(f[0], shift), x), f1_minus_y);
  }
  return SylvesterResultant(InterpolateAtIntegers(std::move(inner)), MinusConstant(f[2], z));
}

Error Invalid(Status status, std::string message) { return Error{status, std::move(message), {}}; }

}  // namespace

double Polynomial3::Value(const Point3& p) const {
  double sum = 0;
  for (const Monomial3& m : terms) {
    sum += m.coefficient * std::pow(p.x, m.i) * std::pow(p.y, m.j) * std::pow(p.z, m.k);
  }
  return sum;
}

double Polynomial3::Magnitude(const Point3& p) const {
  double sum = 0;
  for (const Monomial3& m : terms) {
    sum += std::abs(m.coefficient * std::pow(p.x, m.i) * std::pow(p.y, m.j) * std::pow(p.z, m.k));
  }
  return sum;
}

int Polynomial3::Degree() const {
  int degree = -1;
  for (const Monomial3& m : terms) degree = std::max(degree, m.i + m.j + m.k);
  return degree;
}

Result<Polynomial3> EnvelopeResultant(const std::array<std::vector<double>, 3>& f, double level) {
  if (!std::isfinite(level)) return Invalid(Status::kNonFiniteCoordinate, "level is not finite");
  std::array<Poly, 3> exact;
  for (std::size_t d = 0; d < 3; ++d) {
    const std::string which = "f[" + std::to_string(d) + "]";
    for (const double c : f[d]) {
      if (!std::isfinite(c)) {
        return Invalid(Status::kNonFiniteCoordinate, which + " has a non-finite coefficient");
      }
    }
    if (f[d].size() < 2 || f[d].back() == 0) {
      return Invalid(Status::kZeroVolume,
                     which +
                         " has degree 0 or a zero leading coefficient: the envelope lies "
                         "in one plane");
    }
    if (f[d].size() - 1 > static_cast<std::size_t>(kMaxEnvelopeDegree)) {
      return Invalid(Status::kLimitExceeded,
                     which + " has degree above " + std::to_string(kMaxEnvelopeDegree));
    }
    for (const double c : f[d]) exact[d].emplace_back(c);  // exact: a double is a rational
  }
  const Rational exact_level(level);
  const std::size_t d0 = exact[0].size() - 1, d1 = exact[1].size() - 1, d2 = exact[2].size() - 1;
  const std::size_t nx = d1 * d2 + 1, ny = d0 * d2 + 1, nz = d0 * d1 + 1;

  // Tensor Newton interpolation: values on the grid, then along z, y and x.
  std::vector<Rational> grid(nx * ny * nz);
  const auto at = [&](std::size_t a, std::size_t b, std::size_t c) -> Rational& {
    return grid[(a * ny + b) * nz + c];
  };
  for (std::size_t a = 0; a < nx; ++a) {
    for (std::size_t b = 0; b < ny; ++b) {
      for (std::size_t c = 0; c < nz; ++c) {
        at(a, b, c) = EnvelopeAt(exact, exact_level, long(a), long(b), long(c));
      }
    }
  }
  const auto along = [&](std::size_t n, auto&& slot, std::size_t p, std::size_t q) {
    std::vector<Rational> values(n);
    for (std::size_t t = 0; t < n; ++t) values[t] = slot(p, q, t);
    const Poly coefficients = InterpolateAtIntegers(std::move(values));
    for (std::size_t t = 0; t < n; ++t) slot(p, q, t) = coefficients[t];
  };
  for (std::size_t a = 0; a < nx; ++a) {
    for (std::size_t b = 0; b < ny; ++b) {
      along(
          nz, [&](std::size_t p, std::size_t q, std::size_t t) -> Rational& { return at(p, q, t); },
          a, b);
    }
  }
  for (std::size_t a = 0; a < nx; ++a) {
    for (std::size_t c = 0; c < nz; ++c) {
      along(
          ny, [&](std::size_t p, std::size_t q, std::size_t t) -> Rational& { return at(p, t, q); },
          a, c);
    }
  }
  for (std::size_t b = 0; b < ny; ++b) {
    for (std::size_t c = 0; c < nz; ++c) {
      along(
          nx, [&](std::size_t p, std::size_t q, std::size_t t) -> Rational& { return at(t, p, q); },
          b, c);
    }
  }

  // Scaled exactly so that the largest |coefficient| is 1: no overflow in
  // the conversion, whatever the determinants' scale.
  Rational largest = 0;
  for (const Rational& v : grid) largest = std::max(largest, Rational(abs(v)));
  Polynomial3 psi;
  if (sgn(largest) == 0) return psi;
  for (std::size_t a = 0; a < nx; ++a) {
    for (std::size_t b = 0; b < ny; ++b) {
      for (std::size_t c = 0; c < nz; ++c) {
        if (sgn(at(a, b, c)) == 0) continue;
        const Rational scaled = at(a, b, c) / largest;
        psi.terms.push_back({int(a), int(b), int(c), scaled.get_d()});
      }
    }
  }
  return psi;
}

}  // namespace cspace::geometry
