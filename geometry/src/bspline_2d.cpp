#include "cspace/geometry/bspline_2d.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/validate_2d.h"

namespace cspace::geometry {
namespace {

// A homogeneous point (w x, w y, w).
struct H {
  double x = 0, y = 0, w = 0;
};
H Lerp(const H& a, const H& b, double u) {
  return {a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, a.w + (b.w - a.w) * u};
}

std::vector<H> Homogeneous(const Bezier2& c) {
  std::vector<H> h(c.points.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double w = c.weight(i);
    h[i] = {c.points[i].x * w, c.points[i].y * w, w};
  }
  return h;
}

Bezier2 FromHomogeneous(const std::vector<H>& h, bool rational) {
  Bezier2 c;
  c.points.resize(h.size());
  if (rational) c.weights.resize(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    c.points[i] = {h[i].x / h[i].w, h[i].y / h[i].w};
    if (rational) c.weights[i] = h[i].w;
  }
  return c;
}

// The de Casteljau triangle at u: left holds the control points of [0, u],
// right those of [u, 1].
void Casteljau(std::vector<H> h, double u, std::vector<H>* left, std::vector<H>* right) {
  const std::size_t n = h.size();
  if (left) left->assign(n, H{});
  if (right) right->assign(n, H{});
  for (std::size_t r = 0; r < n; ++r) {
    if (left) (*left)[r] = h[0];
    if (right) (*right)[n - 1 - r] = h[n - 1 - r];
    for (std::size_t i = 0; i + 1 < n - r; ++i) h[i] = Lerp(h[i], h[i + 1], u);
  }
}

Error CurveError(Status status, std::string message, int input_id, int vertex) {
  return Error{status, std::move(message), {Location{input_id, Location::kOuterRing, vertex}}};
}

}  // namespace

Result<BSpline2> ValidateBSpline(const BSpline2& c, int input_id) {
  const int n = static_cast<int>(c.points.size());
  if (c.degree < 1) {
    return CurveError(Status::kMalformedText, "degree must be at least 1", input_id, -1);
  }
  if (n < c.degree + 1) {
    return CurveError(Status::kTooFewVertices,
                      "a degree-" + std::to_string(c.degree) + " curve needs at least " +
                          std::to_string(c.degree + 1) + " control points",
                      input_id, -1);
  }
  if (c.knots.size() != static_cast<std::size_t>(n + c.degree + 1)) {
    return CurveError(Status::kMalformedText,
                      "expected " + std::to_string(n + c.degree + 1) + " knots, got " +
                          std::to_string(c.knots.size()),
                      input_id, -1);
  }
  for (std::size_t i = 0; i < c.knots.size(); ++i) {
    if (!std::isfinite(c.knots[i])) {
      return CurveError(Status::kNonFiniteCoordinate, "knot " + std::to_string(i) + " not finite",
                        input_id, -1);
    }
    if (i > 0 && c.knots[i] < c.knots[i - 1]) {
      return CurveError(Status::kMalformedText, "knot " + std::to_string(i) + " decreases",
                        input_id, -1);
    }
  }
  const std::size_t d = static_cast<std::size_t>(c.degree);
  if (c.knots[d] != c.knots.front() || c.knots[c.knots.size() - 1 - d] != c.knots.back()) {
    return CurveError(Status::kMalformedText,
                      "knots must be clamped: the first and last repeated degree + 1 times",
                      input_id, -1);
  }
  if (!(c.knots.back() > c.knots.front())) {
    return CurveError(Status::kMalformedText, "the knot interval is empty", input_id, -1);
  }
  for (std::size_t i = d + 1, run = 1; i + d + 1 < c.knots.size(); ++i) {
    run = c.knots[i] == c.knots[i - 1] ? run + 1 : 1;
    if (run > d) {
      return CurveError(Status::kMalformedText,
                        "interior knot " + std::to_string(i) + " repeated more than degree times",
                        input_id, -1);
    }
  }
  if (!c.weights.empty() && c.weights.size() != c.points.size()) {
    return CurveError(Status::kMalformedText, "expected one weight per control point", input_id,
                      -1);
  }
  for (int i = 0; i < n; ++i) {
    const Point2& p = c.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return CurveError(Status::kNonFiniteCoordinate, "control point not finite", input_id, i);
    }
    if (std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate) {
      return CurveError(Status::kCoordinateTooLarge, "control point above 1e100", input_id, i);
    }
    if (!c.weights.empty() && !(c.weights[i] > 0 && std::isfinite(c.weights[i]))) {
      return CurveError(Status::kMalformedText, "weight must be positive and finite", input_id, i);
    }
  }
  return c;
}

Point2 Evaluate(const Bezier2& c, double u) {
  std::vector<H> h = Homogeneous(c);
  for (std::size_t r = h.size(); r > 1; --r) {
    for (std::size_t i = 0; i + 1 < r; ++i) h[i] = Lerp(h[i], h[i + 1], u);
  }
  return {h[0].x / h[0].w, h[0].y / h[0].w};
}

double EvaluateWeight(const Bezier2& c, double u) {
  if (!c.rational()) return 1.0;
  std::vector<double> w = c.weights;
  for (std::size_t r = w.size(); r > 1; --r) {
    for (std::size_t i = 0; i + 1 < r; ++i) w[i] += (w[i + 1] - w[i]) * u;
  }
  return w[0];
}

CurveJet EvaluateJet(const Bezier2& c, double u) {
  // Homogeneous value and derivatives from the last three rows of the de
  // Casteljau triangle: with q0, q1, q2 the degree-2 row, P = the point,
  // P' = d (row1[1] - row1[0]), P'' = d (d - 1) (q2 - 2 q1 + q0).
  std::vector<H> h = Homogeneous(c);
  const int d = c.degree();
  H q[3] = {};
  H r1[2] = {};
  for (std::size_t r = h.size(); r > 1; --r) {
    if (r == 3) std::copy(h.begin(), h.begin() + 3, q);
    if (r == 2) std::copy(h.begin(), h.begin() + 2, r1);
    for (std::size_t i = 0; i + 1 < r; ++i) h[i] = Lerp(h[i], h[i + 1], u);
  }
  const H p = h[0];
  H p1{}, p2{};
  if (d >= 1) p1 = {d * (r1[1].x - r1[0].x), d * (r1[1].y - r1[0].y), d * (r1[1].w - r1[0].w)};
  if (d >= 2) {
    const double k = d * (d - 1.0);
    p2 = {k * (q[2].x - 2 * q[1].x + q[0].x), k * (q[2].y - 2 * q[1].y + q[0].y),
          k * (q[2].w - 2 * q[1].w + q[0].w)};
  }
  // C = P / w; C' = (P' - w' C) / w; C'' = (P'' - 2 w' C' - w'' C) / w.
  CurveJet j;
  j.p = {p.x / p.w, p.y / p.w};
  j.d1 = {(p1.x - p1.w * j.p.x) / p.w, (p1.y - p1.w * j.p.y) / p.w};
  j.d2 = {(p2.x - 2 * p1.w * j.d1.x - p2.w * j.p.x) / p.w,
          (p2.y - 2 * p1.w * j.d1.y - p2.w * j.p.y) / p.w};
  return j;
}

Bezier2 SubCurve(const Bezier2& c, double u0, double u1) {
  CSPACE_ASSERT(0 <= u0 && u0 < u1 && u1 <= 1);
  std::vector<H> right, mid;
  Casteljau(Homogeneous(c), u0, nullptr, &right);
  // [u0, 1] is now [0, 1]: u1 maps to (u1 - u0) / (1 - u0).
  const double v = u1 >= 1 ? 1.0 : (u1 - u0) / (1 - u0);
  Casteljau(right, v, &mid, nullptr);
  return FromHomogeneous(mid, c.rational());
}

Bezier2 Reversed(Bezier2 c) {
  std::reverse(c.points.begin(), c.points.end());
  std::reverse(c.weights.begin(), c.weights.end());
  return c;
}

Bezier2 Elevated(const Bezier2& c, int degree) {
  std::vector<H> h = Homogeneous(c);
  for (int d = c.degree(); d < degree; ++d) {
    std::vector<H> e(h.size() + 1);
    e.front() = h.front();
    e.back() = h.back();
    for (int i = 1; i <= d; ++i) {
      const double a = static_cast<double>(i) / (d + 1);
      e[i] = Lerp(h[i], h[i - 1], a);  // a P_{i-1} + (1 - a) P_i
    }
    h = std::move(e);
  }
  return FromHomogeneous(h, c.rational());
}

Point2 Evaluate(const BSpline2& c, double t) {
  const int p = c.degree;
  const int n = static_cast<int>(c.points.size());
  t = std::clamp(t, c.knots.front(), c.knots.back());
  // The span k with knots[k] <= t < knots[k + 1] (the last span at the end).
  int k =
      static_cast<int>(std::upper_bound(c.knots.begin(), c.knots.end(), t) - c.knots.begin()) - 1;
  k = std::min(k, n - 1);
  std::vector<H> d(p + 1);
  for (int j = 0; j <= p; ++j) {
    const int i = k - p + j;
    const double w = c.weights.empty() ? 1.0 : c.weights[i];
    d[j] = {c.points[i].x * w, c.points[i].y * w, w};
  }
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const int i = k - p + j;
      const double den = c.knots[i + p - r + 1] - c.knots[i];
      const double a = den > 0 ? (t - c.knots[i]) / den : 0.0;
      d[j] = Lerp(d[j - 1], d[j], a);
    }
  }
  return {d[p].x / d[p].w, d[p].y / d[p].w};
}

std::vector<Bezier2> BezierSegments(const BSpline2& c) {
  // Boehm's knot insertion, one knot at a time, until every interior knot has
  // multiplicity degree; then span i's control points are points
  // [i d, i d + d].
  const int p = c.degree;
  std::vector<double> knots = c.knots;
  std::vector<H> pts(c.points.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double w = c.weights.empty() ? 1.0 : c.weights[i];
    pts[i] = {c.points[i].x * w, c.points[i].y * w, w};
  }
  for (std::size_t k = static_cast<std::size_t>(p) + 1; k + p + 1 < knots.size();) {
    std::size_t mult = 1;
    while (k + mult + p + 1 < knots.size() && knots[k + mult] == knots[k]) ++mult;
    if (mult >= static_cast<std::size_t>(p)) {
      k += mult;
      continue;
    }
    // Insert t = knots[k] once; its span is that of the run's last knot
    // (knots[span] <= t < knots[span + 1]).
    const double t = knots[k];
    const int span = static_cast<int>(k + mult) - 1;
    std::vector<H> next(pts.size() + 1);
    for (int i = 0; i <= span - p; ++i) next[i] = pts[i];
    for (int i = span - p + 1; i <= span; ++i) {
      const double a = (t - knots[i]) / (knots[i + p] - knots[i]);
      next[i] = Lerp(pts[i - 1], pts[i], a);
    }
    for (std::size_t i = span; i < pts.size(); ++i) next[i + 1] = pts[i];
    knots.insert(knots.begin() + static_cast<std::ptrdiff_t>(k), t);
    pts = std::move(next);
  }
  std::vector<Bezier2> out;
  const std::size_t segments = (pts.size() - 1) / p;
  for (std::size_t s = 0; s < segments; ++s) {
    std::vector<H> h(pts.begin() + static_cast<std::ptrdiff_t>(s * p),
                     pts.begin() + static_cast<std::ptrdiff_t>(s * p + p + 1));
    out.push_back(FromHomogeneous(h, !c.weights.empty()));
  }
  return out;
}

BSpline2 JoinSegments(const std::vector<Bezier2>& segments) {
  CSPACE_ASSERT(!segments.empty());
  BSpline2 c;
  c.degree = segments.front().degree();
  const bool rational =
      std::any_of(segments.begin(), segments.end(), [](const Bezier2& s) { return s.rational(); });
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Bezier2& b = segments[s];
    CSPACE_ASSERT(b.degree() == c.degree);
    // A shared end's weight: the next segment is scaled so its first weight
    // equals the previous segment's last (a rational segment is unchanged by
    // scaling all its weights).
    const double scale = (s == 0 || !rational) ? 1.0 : c.weights.back() / b.weight(0);
    for (std::size_t i = s == 0 ? 0 : 1; i < b.points.size(); ++i) {
      c.points.push_back(b.points[i]);
      if (rational) c.weights.push_back(b.weight(i) * scale);
    }
  }
  for (int i = 0; i <= c.degree; ++i) c.knots.push_back(0);
  for (std::size_t s = 1; s < segments.size(); ++s) {
    for (int i = 0; i < c.degree; ++i) c.knots.push_back(static_cast<double>(s));
  }
  for (int i = 0; i <= c.degree; ++i) c.knots.push_back(static_cast<double>(segments.size()));
  return c;
}

Bezier2 CircularArc(Point2 center, double radius, double a0, double a1) {
  const double half = (a1 - a0) / 2;
  const double mid = (a0 + a1) / 2;
  const double far = radius / std::cos(half);
  Bezier2 c;
  c.points = {{center.x + radius * std::cos(a0), center.y + radius * std::sin(a0)},
              {center.x + far * std::cos(mid), center.y + far * std::sin(mid)},
              {center.x + radius * std::cos(a1), center.y + radius * std::sin(a1)}};
  c.weights = {1.0, std::cos(half), 1.0};
  return c;
}

}  // namespace cspace::geometry
