#include "sphere_predicates.h"

#include <CGAL/Mpzf.h>

#include <cmath>

namespace cspace::geometry::detail {
namespace {

constexpr double kUnit = 0x1p-53;  // unit roundoff of double
// Absolute rounding error of one operation in the subnormal range, and the
// rounding of the bound's own evaluation, are covered by kTiny per operation
// and by kSafety on the final bound.
constexpr double kTiny = 0x1p-1070;
constexpr double kSafety = 1.0 + 0x1p-40;

Bounded operator+(Bounded a, Bounded b) {
  const double r = a.v + b.v;
  return {r, a.e + b.e + kUnit * std::fabs(r) + kTiny};
}
Bounded operator-(Bounded a, Bounded b) {
  const double r = a.v - b.v;
  return {r, a.e + b.e + kUnit * std::fabs(r) + kTiny};
}
Bounded operator*(Bounded a, Bounded b) {
  const double r = a.v * b.v;
  return {r, std::fabs(a.v) * b.e + std::fabs(b.v) * a.e + a.e * b.e + kUnit * std::fabs(r) + kTiny};
}

// The sign of a filtered value, or 2 when the filter cannot decide (also for
// overflow: an infinite or NaN value or bound never passes).
int FilteredSign(Bounded x) {
  const double bound = x.e * kSafety;
  if (x.v > bound) return 1;
  if (-x.v > bound) return -1;
  return 2;
}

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
V3<N> NormalOf(const Point3& p0, const Point3& p1, const Point3& p2) {
  const V3<N> d1{N(p1.x) - N(p0.x), N(p1.y) - N(p0.y), N(p1.z) - N(p0.z)};
  const V3<N> d2{N(p2.x) - N(p0.x), N(p2.y) - N(p0.y), N(p2.z) - N(p0.z)};
  return Cross(d1, d2);
}

using Exact = CGAL::Mpzf;

V3<Exact> ExactNormal(const SphereDir& d) { return NormalOf<Exact>(d.p0, d.p1, d.p2); }

V3<Bounded> Approx(const SphereDir& d) { return {d.n[0], d.n[1], d.n[2]}; }

template <class N>
N OrientValue(const V3<N>& a, const V3<N>& b, const V3<N>& c) {
  return Dot(a, Cross(b, c));
}

template <class N>
N SideAlongValue(const V3<N>& n, const V3<N>& a, const V3<N>& b) {
  return Dot(n, n) * Dot(a, b) - Dot(n, a) * Dot(n, b);
}

}  // namespace

SphereDir MakeSphereDir(const Point3& p0, const Point3& p1, const Point3& p2) {
  const V3<Bounded> d1{Bounded{p1.x, 0} - Bounded{p0.x, 0}, Bounded{p1.y, 0} - Bounded{p0.y, 0},
                       Bounded{p1.z, 0} - Bounded{p0.z, 0}};
  const V3<Bounded> d2{Bounded{p2.x, 0} - Bounded{p0.x, 0}, Bounded{p2.y, 0} - Bounded{p0.y, 0},
                       Bounded{p2.z, 0} - Bounded{p0.z, 0}};
  const V3<Bounded> n = Cross(d1, d2);
  return SphereDir{{n.x, n.y, n.z}, p0, p1, p2};
}

int Orient(const SphereDir& a, const SphereDir& b, const SphereDir& c, PredicateCounter& counter) {
  const int s = FilteredSign(OrientValue(Approx(a), Approx(b), Approx(c)));
  if (s != 2) return s;
  ++counter.exact;
  return CGAL::sign(OrientValue(ExactNormal(a), ExactNormal(b), ExactNormal(c)));
}

int SideAlong(const SphereDir& n, const SphereDir& a, const SphereDir& b,
              PredicateCounter& counter) {
  const int s = FilteredSign(SideAlongValue(Approx(n), Approx(a), Approx(b)));
  if (s != 2) return s;
  ++counter.exact;
  return CGAL::sign(SideAlongValue(ExactNormal(n), ExactNormal(a), ExactNormal(b)));
}

bool SameDirection(const SphereDir& a, const SphereDir& b, PredicateCounter& counter) {
  const V3<Bounded> aa = Approx(a), bb = Approx(b);
  const V3<Bounded> c = Cross(aa, bb);
  if (FilteredSign(c.x) % 2 != 0 || FilteredSign(c.y) % 2 != 0 || FilteredSign(c.z) % 2 != 0) {
    return false;  // some component certainly nonzero (sign +-1)
  }
  const int dot = FilteredSign(Dot(aa, bb));
  if (dot == -1) return false;
  ++counter.exact;
  const V3<Exact> ea = ExactNormal(a), eb = ExactNormal(b);
  const V3<Exact> ec = Cross(ea, eb);
  if (CGAL::sign(ec.x) != 0 || CGAL::sign(ec.y) != 0 || CGAL::sign(ec.z) != 0) return false;
  return CGAL::sign(Dot(ea, eb)) > 0;
}

double ApproxDot(const SphereDir& a, const SphereDir& b) {
  return a.n[0].v * b.n[0].v + a.n[1].v * b.n[1].v + a.n[2].v * b.n[2].v;
}

}  // namespace cspace::geometry::detail
