#pragma once
// Internal: exact arithmetic on floating-point expansions (Shewchuk,
// "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates", 1997): a value is an unevaluated sum of doubles, nonoverlapping
// and in increasing magnitude, so its sign is the sign of its last
// component. Products are split exactly with fma. Exact as long as no
// operation overflows and no product underflows; callers check the ranges of
// their inputs first (ExactRange) and otherwise use CGAL::Mpzf.

#include <cmath>

namespace cspace::geometry::detail {

// Knuth's TwoSum: s + e == a + b exactly, s = fl(a + b).
inline void TwoSum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  e = (a - (s - bv)) + (b - bv);
}

// Whether a - b is a double: its TwoSum error is zero (an infinite
// difference gives a NaN error, never zero).
inline bool ExactDifference(double a, double b) {
  double s, e;
  TwoSum(a, -b, s, e);
  return e == 0;
}

// Whether a coordinate difference d is one expansions can take in products of
// `factors` (2 or 3) such numbers: zero, or of magnitude in [2^-480, 2^500]
// for two, [2^-280, 2^300] for three. Then every product, and the rounding
// error of every part of one, is a double that neither overflows nor
// underflows (an fma's error is exact when the factors' exponents sum to at
// least -970).
inline bool ExactRange(double d, int factors) {
  const double m = std::fabs(d);
  const double lo = factors == 2 ? 0x1p-480 : 0x1p-280, hi = factors == 2 ? 0x1p500 : 0x1p300;
  return d == 0 || (m >= lo && m <= hi);
}

// h = e + b (Grow-Expansion, zero components dropped); returns h's length.
// h may not alias e. Lengths: at most n + 1.
inline int Grow(const double* e, int n, double b, double* h) {
  int k = 0;
  double q = b;
  for (int i = 0; i < n; ++i) {
    double s, err;
    TwoSum(q, e[i], s, err);
    q = s;
    if (err != 0) h[k++] = err;
  }
  if (q != 0 || k == 0) h[k++] = q;
  return k;
}

// h = e * b (Scale-Expansion, zero components dropped); at most 2 n long.
inline int Scale(const double* e, int n, double b, double* h) {
  int k = 0;
  double q = e[0] * b;
  double err = std::fma(e[0], b, -q);
  if (err != 0) h[k++] = err;
  for (int i = 1; i < n; ++i) {
    const double p1 = e[i] * b;
    const double p0 = std::fma(e[i], b, -p1);
    double s;
    TwoSum(q, p0, s, err);
    if (err != 0) h[k++] = err;
    TwoSum(p1, s, q, err);
    if (err != 0) h[k++] = err;
  }
  if (q != 0 || k == 0) h[k++] = q;
  return k;
}

// h = e + f, by growing e by each component of f; at most n + m long.
// scratch holds n + m doubles; neither may alias the inputs.
inline int Sum(const double* e, int n, const double* f, int m, double* h, double* scratch) {
  double* from = scratch;
  double* to = h;
  for (int i = 0; i < n; ++i) from[i] = e[i];
  int len = n;
  for (int j = 0; j < m; ++j) {
    len = Grow(from, len, f[j], to);
    double* t = from;
    from = to;
    to = t;
  }
  if (from != h) {
    for (int i = 0; i < len; ++i) h[i] = from[i];
  }
  return len;
}

// a * b - c * d exactly, as an expansion of at most 4 components.
inline int TwoByTwo(double a, double b, double c, double d, double* h) {
  const double p = a * b, q = c * d;
  const double pe = std::fma(a, b, -p), qe = std::fma(c, d, -q);
  double x[2] = {pe, p}, y[4];
  // [pe, p] is an expansion; grow it by -qe and -q.
  int n = Grow(x, 2, -qe, y);
  return Grow(y, n, -q, h);
}

// h = e * f, the sum of e scaled by each component of f; at most 2 n m
// long. h and scratch hold 2 n m doubles each and alias nothing.
inline int Product(const double* e, int n, const double* f, int m, double* h, double* scratch) {
  double part[64], sum[128];
  int len = 0;
  for (int j = 0; j < m; ++j) {
    const int k = Scale(e, n, f[j], part);
    len = Sum(h, len, part, k, sum, scratch);
    for (int i = 0; i < len; ++i) h[i] = sum[i];
  }
  if (len == 0) h[len++] = 0.0;
  return len;
}

// The sign of l + r from the signs of l and r, when they do not cancel
// (either is zero, or both agree); 2 when they may.
inline int SignOfSum(int l, int r) { return l == 0 || r == 0 || l == r ? (l != 0 ? l : r) : 2; }

inline int Sign(const double* e, int n) {
  for (int i = n - 1; i >= 0; --i) {
    if (e[i] != 0) return e[i] > 0 ? 1 : -1;
  }
  return 0;
}

}  // namespace cspace::geometry::detail
