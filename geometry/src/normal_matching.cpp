#include "cspace/geometry/normal_matching.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace cspace::geometry {

namespace {

using Vec = std::array<double, 3>;

Vec Cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double Dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double Norm(const Vec& a) { return std::sqrt(Dot(a, a)); }
bool Parallel(const Vec& a, const Vec& b) {
  const Vec c = Cross(a, b);
  return c[0] == 0 && c[1] == 0 && c[2] == 0;
}

// The basis vectors (a, b, c) of the terms that have a normal, one per
// parallel class.
std::vector<Vec> BasisClasses(const std::vector<PeriodicTerm>& psi) {
  std::vector<Vec> out;
  for (const PeriodicTerm& t : psi) {
    const Vec p{t.a, t.b, t.c};
    if (t.mu == 0 || t.kappa == 0 || (p[0] == 0 && p[1] == 0 && p[2] == 0)) continue;
    if (std::none_of(out.begin(), out.end(), [&](const Vec& q) { return Parallel(p, q); })) {
      out.push_back(p);
    }
  }
  return out;
}

// psi, its gradient (eq. 4.3) and its Hessian at r.
struct Jet {
  double value = 0;
  Vec grad{0, 0, 0};
  std::array<Vec, 3> hessian{};
};

Jet Evaluate(const std::vector<PeriodicTerm>& psi, const Vec& r) {
  Jet j;
  for (const PeriodicTerm& t : psi) {
    const double w = 2 * std::numbers::pi * t.kappa;
    const Vec p{t.a, t.b, t.c};
    const double theta = w * (Dot(p, r) + t.d);
    const double c = std::cos(theta), s = std::sin(theta);
    j.value += t.mu * c;
    for (int i = 0; i < 3; ++i) {
      j.grad[i] -= t.mu * w * s * p[i];
      for (int k = 0; k < 3; ++k) j.hessian[i][k] -= t.mu * w * w * c * p[i] * p[k];
    }
  }
  return j;
}

// Solves m x = b by Cramer's rule; false when m is singular.
bool Solve3(const std::array<Vec, 3>& m, const Vec& b, Vec* x) {
  const double det = Dot(m[0], Cross(m[1], m[2]));
  if (!(std::abs(det) > 1e-300)) return false;
  for (int c = 0; c < 3; ++c) {
    std::array<Vec, 3> mc = m;
    for (int r = 0; r < 3; ++r) mc[r][c] = b[r];
    (*x)[c] = Dot(mc[0], Cross(mc[1], mc[2])) / det;
  }
  return true;
}

// Within the box grown by `margin` on every side.
bool InBox(const Vec& r, const Box3& box, double margin) {
  return r[0] >= box.lo.x - margin && r[0] <= box.hi.x + margin && r[1] >= box.lo.y - margin &&
         r[1] <= box.hi.y + margin && r[2] >= box.lo.z - margin && r[2] <= box.hi.z + margin;
}

// Newton from `r` on (psi, t1 . grad, t2 . grad) = 0; the root or nothing.
bool Newton(const std::vector<PeriodicTerm>& psi, const Box3& box, const Vec& t1, const Vec& t2,
            double size, Vec* r) {
  for (int it = 0; it < 50; ++it) {
    const Jet j = Evaluate(psi, *r);
    const Vec f{j.value, Dot(t1, j.grad), Dot(t2, j.grad)};
    std::array<Vec, 3> jac{j.grad, Vec{}, Vec{}};
    for (int k = 0; k < 3; ++k) {
      jac[1][k] = Dot(t1, j.hessian[k]);
      jac[2][k] = Dot(t2, j.hessian[k]);
    }
    Vec step;
    if (!Solve3(jac, f, &step)) return false;
    // A step at most a quarter of the box keeps Newton near its start.
    const double len = Norm(step), cap = 0.25 * size;
    const double scale = len > cap ? cap / len : 1.0;
    for (int k = 0; k < 3; ++k) (*r)[k] -= scale * step[k];
    // Iterates may leave the box a little on the way to a root on its face.
    if (!InBox(*r, box, 0.25 * size)) return false;
    if (len < 1e-14 * (1 + size)) break;
  }
  return InBox(*r, box, 1e-9 * size);  // the rest is judged by the caller's acceptance test
}

}  // namespace

NormalMatchingCase ClassifyNormalMatching(const std::vector<PeriodicTerm>& psi1,
                                          const std::vector<PeriodicTerm>& psi2) {
  using Kind = NormalMatchingCase::Kind;
  const std::vector<Vec> a = BasisClasses(psi1), b = BasisClasses(psi2);
  if (a.empty() || b.empty()) {
    return {Kind::kDegenerate, "a model without a basis vector is constant: it has no normal"};
  }
  const std::vector<Vec>& lamellar = a.size() == 1 ? a : b;
  const std::vector<Vec>& other = a.size() == 1 ? b : a;
  if (lamellar.size() == 1) {
    if (other.size() == 1) {
      if (Parallel(lamellar[0], other[0])) {
        return {Kind::kLamellar, "M1 = M2 = 1 with p1 x p2 = 0: the sum is lamellar"};
      }
      return {Kind::kNoConvolution, "M1 = M2 = 1 with p1 x p2 != 0: no convolution surface"};
    }
    if (other.size() == 2 && Dot(lamellar[0], Cross(other[0], other[1])) != 0) {
      return {Kind::kNoConvolution,
              "M1 = 1, M2 = 2 with p1 . (p2 x p2') != 0: the necessary condition fails"};
    }
    return {Kind::kLamellar, "one model is lamellar: its sum, if any, is lamellar (§4 Remark)"};
  }
  for (const Vec& p : a) {
    for (const Vec& q : b) {
      if (!Parallel(p, q)) return {Kind::kGeneral, "eq. 4.7 has terms to solve"};
    }
  }
  return {Kind::kDegenerate,
          "every basis vector of one model is parallel to every one of the other: eq. 4.7 has "
          "no solutions"};
}

std::vector<Point3> PointsWithNormal(const std::vector<PeriodicTerm>& psi, const Box3& box,
                                     const Point3& normal, int seeds_per_axis) {
  const Vec n0{normal.x, normal.y, normal.z};
  const double nn = Norm(n0);
  const Vec n{n0[0] / nn, n0[1] / nn, n0[2] / nn};
  // t1, t2: an orthonormal basis of n's normal plane.
  const Vec helper = std::abs(n[0]) < 0.6 ? Vec{1, 0, 0} : Vec{0, 1, 0};
  Vec t1 = Cross(n, helper);
  const double l1 = Norm(t1);
  t1 = {t1[0] / l1, t1[1] / l1, t1[2] / l1};
  const Vec t2 = Cross(n, t1);
  const Vec extent{box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  const double size = Norm(extent);
  double magnitude = 0;
  for (const PeriodicTerm& t : psi) magnitude += std::abs(t.mu);
  std::vector<Point3> out;
  for (int i = 0; i < seeds_per_axis; ++i) {
    for (int j = 0; j < seeds_per_axis; ++j) {
      for (int k = 0; k < seeds_per_axis; ++k) {
        Vec r{box.lo.x + (i + 0.5) / seeds_per_axis * extent[0],
              box.lo.y + (j + 0.5) / seeds_per_axis * extent[1],
              box.lo.z + (k + 0.5) / seeds_per_axis * extent[2]};
        if (!Newton(psi, box, t1, t2, size, &r)) continue;
        const Jet jet = Evaluate(psi, r);
        const double g = Norm(jet.grad);
        if (!(std::abs(jet.value) <= 1e-10 * (1 + magnitude)) || !(g > 0)) continue;
        // sin of the angle below 1e-8, and pointing along n.
        if (Norm(Cross(jet.grad, n)) > 1e-8 * g || Dot(jet.grad, n) <= 0) continue;
        const Point3 p{r[0], r[1], r[2]};
        const bool seen = std::any_of(out.begin(), out.end(), [&](const Point3& q) {
          return Norm(Vec{p.x - q.x, p.y - q.y, p.z - q.z}) < 1e-7 * size;
        });
        if (!seen) out.push_back(p);
      }
    }
  }
  return out;
}

Result<MatchedNormal> MatchNormal(const std::vector<PeriodicTerm>& psi1, const Box3& box1,
                                  const std::vector<PeriodicTerm>& psi2, const Box3& box2,
                                  const Point3& n, int seeds_per_axis) {
  const NormalMatchingCase c = ClassifyNormalMatching(psi1, psi2);
  using Kind = NormalMatchingCase::Kind;
  if (c.kind == Kind::kDegenerate || c.kind == Kind::kNoConvolution) {
    return Error{Status::kZeroVolume, c.why, {}};
  }
  MatchedNormal out;
  out.on_psi1 = PointsWithNormal(psi1, box1, n, seeds_per_axis);
  out.on_psi2 = PointsWithNormal(psi2, box2, n, seeds_per_axis);
  for (const Point3& a : out.on_psi1) {
    for (const Point3& b : out.on_psi2) out.sums.push_back({a.x + b.x, a.y + b.y, a.z + b.z});
  }
  return out;
}

}  // namespace cspace::geometry
