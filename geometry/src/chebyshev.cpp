#include "cspace/geometry/chebyshev.h"

#include <cmath>
#include <numbers>

namespace cspace::geometry {

std::vector<double> ChebyshevCoefficients(const std::function<double(double)>& f, double a,
                                          double b, int degree, int nodes) {
  std::vector<double> c(static_cast<std::size_t>(degree) + 1, 0.0);
  for (int k = 0; k < nodes; ++k) {
    const double theta = std::numbers::pi * (k + 0.5) / nodes;
    const double v = f(a + (b - a) * (std::cos(theta) + 1) / 2);
    for (int j = 0; j <= degree; ++j) c[static_cast<std::size_t>(j)] += v * std::cos(j * theta);
  }
  for (double& v : c) v *= 2.0 / nodes;
  return c;
}

std::vector<double> ChebyshevToPower(const std::vector<double>& c, double a, double b) {
  const std::size_t n = c.size();
  // T_j as polynomials in t (T_{j+1} = 2 t T_j - T_{j-1}), summed with weights.
  std::vector<double> in_t(n, 0.0), prev(n, 0.0), cur(n, 0.0);
  prev[0] = 1;
  if (n > 1) cur[1] = 1;
  for (std::size_t j = 0; j < n; ++j) {
    const std::vector<double>& T = j == 0 ? prev : cur;
    const double w = j == 0 ? c[0] / 2 : c[j];
    for (std::size_t i = 0; i < n; ++i) in_t[i] += w * T[i];
    if (j >= 1) {
      std::vector<double> next(n, 0.0);
      for (std::size_t i = 0; i + 1 < n; ++i) next[i + 1] = 2 * cur[i];
      for (std::size_t i = 0; i < n; ++i) next[i] -= prev[i];
      prev = cur;
      cur = next;
    }
  }
  // t = alpha x + beta; expand each (alpha x + beta)^i binomially.
  const double alpha = 2 / (b - a), beta = -(a + b) / (b - a);
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double binom = 1;
    for (std::size_t m = 0; m <= i; ++m) {
      out[m] += in_t[i] * binom * std::pow(alpha, double(m)) * std::pow(beta, double(i - m));
      binom = binom * double(i - m) / double(m + 1);
    }
  }
  return out;
}

LinearForm LinearChebyshev(const ImplicitSolid& psi, const Box3& box, int nodes) {
  std::vector<double> t(static_cast<std::size_t>(nodes));
  for (int k = 0; k < nodes; ++k) t[k] = std::cos(std::numbers::pi * (k + 0.5) / nodes);
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  const auto at = [&](int d, double s) { return lo[d] + (hi[d] - lo[d]) * (s + 1) / 2; };
  double c0 = 0, c[3] = {0, 0, 0};
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < nodes; ++j) {
      for (int k = 0; k < nodes; ++k) {
        const double v = psi.Value({at(0, t[i]), at(1, t[j]), at(2, t[k])});
        c0 += v;
        c[0] += v * t[i], c[1] += v * t[j], c[2] += v * t[k];
      }
    }
  }
  const double n3 = double(nodes) * nodes * nodes;
  // Mean value, and 2 <psi, T_1(t_d)> per axis; then t_d = (2 x - lo - hi) / (hi - lo).
  LinearForm out{c0 / n3, {}};
  double g[3];
  for (int d = 0; d < 3; ++d) {
    const double b = 2 * c[d] / n3, scale = 2 / (hi[d] - lo[d]);
    g[d] = b * scale;
    out.constant -= b * scale * (lo[d] + hi[d]) / 2;
  }
  out.gradient = {g[0], g[1], g[2]};
  return out;
}

Result<LinearSumPlane> LinearVolumeTranslationPlane(const LinearForm& psi1,
                                                    const LinearForm& psi2) {
  const Point3 &g1 = psi1.gradient, &g2 = psi2.gradient;
  const double n1 = g1.x * g1.x + g1.y * g1.y + g1.z * g1.z;
  const double n2 = g2.x * g2.x + g2.y * g2.y + g2.z * g2.z;
  if (!(n1 > 0) || !(n2 > 0)) {
    return Error{Status::kZeroVolume, "a linear approximation has a zero gradient", {}};
  }
  const Point3 cross{g1.y * g2.z - g1.z * g2.y, g1.z * g2.x - g1.x * g2.z,
                     g1.x * g2.y - g1.y * g2.x};
  if (std::sqrt(cross.x * cross.x + cross.y * cross.y + cross.z * cross.z) >
      1e-9 * std::sqrt(n1 * n2)) {
    return Error{Status::kZeroVolume,
                 "the gradients are not parallel: no Lagrange multipliers solve eq. 5.4",
                 {}};
  }
  const double s = (g1.x * g2.x + g1.y * g2.y + g1.z * g2.z) / n1;
  LinearSumPlane out;
  out.kind = s > 0 ? LinearSumPlane::Kind::kHalfSpace : LinearSumPlane::Kind::kOpposed;
  out.plane = {psi2.constant + s * psi1.constant, g2};
  return out;
}

}  // namespace cspace::geometry
