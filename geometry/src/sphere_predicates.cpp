#include "sphere_predicates.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <cmath>

namespace cspace::geometry::detail {
namespace {

constexpr double kUnit = 0x1p-53;  // unit roundoff of double
// Below this magnitude products may lose relative accuracy to underflow: such
// inputs go to the exact path.
constexpr double kTinyProduct = 1e-250;
// Covers the rounding of the bound's own evaluation and the second-order
// terms (products of relative errors, each far below 1e-6) left out below.
constexpr double kSafety = 1.01;

template <class N>
struct V3 {
  N x, y, z;
};

template <class N>
N Dot(const V3<N>& a, const V3<N>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class N>
V3<N> Cross(const V3<N>& a, const V3<N>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class N>
N OrientValue(const V3<N>& a, const V3<N>& b, const V3<N>& c) {
  return Dot(a, Cross(b, c));
}

template <class N>
N SideAlongValue(const V3<N>& n, const V3<N>& a, const V3<N>& b) {
  return Dot(n, n) * Dot(a, b) - Dot(n, a) * Dot(n, b);
}

using Exact = CGAL::Mpzf;

V3<Exact> ExactNormal(const SphereDir& d) {
  const Point3 &p0 = d.src[0], &p1 = d.src[1], &p2 = d.src[2];
  const V3<Exact> d1{Exact(p1.x) - p0.x, Exact(p1.y) - p0.y, Exact(p1.z) - p0.z};
  const V3<Exact> d2{Exact(p2.x) - p0.x, Exact(p2.y) - p0.y, Exact(p2.z) - p0.z};
  return Cross(d1, d2);
}

V3<double> Approx(const SphereDir& d) { return {d.v[0], d.v[1], d.v[2]}; }

int Sign(double x) { return (x > 0) - (x < 0); }

// A double with a running bound on its absolute error (construction of the
// normals only; the predicates use the static bounds below).
struct Bounded {
  double v, e;
};
Bounded Sub(Bounded a, Bounded b) {
  const double r = a.v - b.v;
  return {r, a.e + b.e + kUnit * std::fabs(r)};
}
Bounded Mul(Bounded a, Bounded b) {
  const double r = a.v * b.v;
  return {r, std::fabs(a.v) * b.e + std::fabs(b.v) * a.e + a.e * b.e + kUnit * std::fabs(r)};
}

}  // namespace

SphereDir MakeSphereDir(const Point3* src) {
  const Point3 &p0 = src[0], &p1 = src[1], &p2 = src[2];
  auto diff = [](double x, double y) { return Sub({x, 0}, {y, 0}); };
  const Bounded d1[3] = {diff(p1.x, p0.x), diff(p1.y, p0.y), diff(p1.z, p0.z)};
  const Bounded d2[3] = {diff(p2.x, p0.x), diff(p2.y, p0.y), diff(p2.z, p0.z)};
  const Bounded n[3] = {Sub(Mul(d1[1], d2[2]), Mul(d1[2], d2[1])),
                        Sub(Mul(d1[2], d2[0]), Mul(d1[0], d2[2])),
                        Sub(Mul(d1[0], d2[1]), Mul(d1[1], d2[0]))};
  const double e = std::max({n[0].e, n[1].e, n[2].e}) * kSafety;
  const double m = std::max({std::fabs(n[0].v), std::fabs(n[1].v), std::fabs(n[2].v)}) + e;
  return SphereDir{{n[0].v, n[1].v, n[2].v}, m, m > 0 ? e / m : 1.0, src};
}

// det(a, b, c) with |a_i - â_i| <= r_a m_a: the six products of the expansion
// differ from their rounded-input counterparts by at most
// m_a m_b m_c (r_a + r_b + r_c) each (first order), and evaluating
// â . (b̂ x ĉ) in double adds at most 8u m_a m_b m_c per product.
int Orient(const SphereDir& a, const SphereDir& b, const SphereDir& c, PredicateCounter& counter) {
  const double mmm = a.m * b.m * c.m;
  if (mmm > kTinyProduct) {
    const double value = OrientValue(Approx(a), Approx(b), Approx(c));
    const double bound = 6.0 * mmm * (a.r + b.r + c.r + 8.0 * kUnit) * kSafety;
    if (std::fabs(value) > bound) return Sign(value);
  }
  ++counter.exact;
  return CGAL::sign(OrientValue(ExactNormal(a), ExactNormal(b), ExactNormal(c)));
}

// (n.n)(a.b) - (n.a)(n.b): each dot of x and y is at most 3 m_x m_y with error
// 3 m_x m_y (r_x + r_y + 3.01u); each product of two dots then errs by at most
// 9 m_n^2 m_a m_b (2 r_n + r_a + r_b + 7.1u), and the difference adds u times
// 18 m_n^2 m_a m_b.
int SideAlong(const SphereDir& n, const SphereDir& a, const SphereDir& b,
              PredicateCounter& counter) {
  const double mmmm = n.m * n.m * a.m * b.m;
  if (mmmm > kTinyProduct) {
    const double value = SideAlongValue(Approx(n), Approx(a), Approx(b));
    const double bound = 9.0 * mmmm * (4.0 * n.r + 2.0 * a.r + 2.0 * b.r + 17.0 * kUnit) * kSafety;
    if (std::fabs(value) > bound) return Sign(value);
  }
  ++counter.exact;
  return CGAL::sign(SideAlongValue(ExactNormal(n), ExactNormal(a), ExactNormal(b)));
}

// A component of a x b errs by at most 2 m_a m_b (r_a + r_b + 2.01u); a . b by
// at most 3 m_a m_b (r_a + r_b + 3.01u).
bool SameDirection(const SphereDir& a, const SphereDir& b, PredicateCounter& counter) {
  const double mm = a.m * b.m;
  if (mm > kTinyProduct) {
    const V3<double> c = Cross(Approx(a), Approx(b));
    const double cross_bound = 2.0 * mm * (a.r + b.r + 2.01 * kUnit) * kSafety;
    if (std::fabs(c.x) > cross_bound || std::fabs(c.y) > cross_bound ||
        std::fabs(c.z) > cross_bound) {
      return false;
    }
    const double dot_bound = 3.0 * mm * (a.r + b.r + 3.01 * kUnit) * kSafety;
    if (Dot(Approx(a), Approx(b)) < -dot_bound) return false;
  }
  ++counter.exact;
  const V3<Exact> ea = ExactNormal(a), eb = ExactNormal(b);
  const V3<Exact> ec = Cross(ea, eb);
  if (CGAL::sign(ec.x) != 0 || CGAL::sign(ec.y) != 0 || CGAL::sign(ec.z) != 0) return false;
  return CGAL::sign(Dot(ea, eb)) > 0;
}

double ApproxDot(const SphereDir& a, const SphereDir& b) {
  return a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2];
}

}  // namespace cspace::geometry::detail
