// The eight convolution curve approximations of Lee, Kim & Elber,
// "Polynomial/Rational Approximation of Minkowski Sum Boundary Curves" (§4),
// their error estimates (§5.2.1), Algorithm 5.1 (§5.2.2) and Algorithm 4.2.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "cspace/geometry/curve_convolution_2d.h"

namespace cspace::geometry {
namespace {

constexpr int kEstimateSamples = 64;  // §5.2.1's sample count per segment
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(Vector2 a, Vector2 b) { return a.x * b.y - a.y * b.x; }
Vector2 Sub(Vector2 a, Vector2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 Add(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
double Dist2(Point2 a, Point2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

// The segment on [u0, u1] of c (u0 <= u1), a constant curve of c's degree
// when u0 == u1.
Bezier2 Restrict(const Bezier2& c, double u0, double u1) {
  if (u1 > u0) return SubCurve(c, u0, u1);
  Bezier2 k;
  k.points.assign(c.points.size(), Evaluate(c, u0));
  return k;
}

CompatiblePair SubPair(const CompatiblePair& p, double u0, double u1, double s0, double s1) {
  return {Restrict(p.c1, u0, u1), Restrict(p.c2, s0, s1)};
}

// --- Bernstein interpolation: a rational segment of known degree from the
// values of its homogeneous coordinates (QAC, rational LRC). ---

double Binomial(int n, int k) {
  double b = 1;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

// Bernstein coefficients of degree `degree` taking values[k] at nodes[k]
// (Chebyshev nodes: the system is well conditioned at these degrees).
// Gaussian elimination with partial pivoting on the (degree + 1)^2 system.
void InterpolateBernstein(const std::vector<double>& nodes, std::vector<std::vector<double>>* rhs,
                          int degree) {
  const int n = degree + 1;
  std::vector<std::vector<double>> m(n, std::vector<double>(n));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      m[k][i] = Binomial(degree, i) * std::pow(nodes[k], i) * std::pow(1 - nodes[k], degree - i);
    }
  }
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r) {
      if (std::fabs(m[r][col]) > std::fabs(m[pivot][col])) pivot = r;
    }
    std::swap(m[col], m[pivot]);
    for (auto& v : *rhs) std::swap(v[col], v[pivot]);
    for (int r = col + 1; r < n; ++r) {
      const double f = m[r][col] / m[col][col];
      for (int c = col; c < n; ++c) m[r][c] -= f * m[col][c];
      for (auto& v : *rhs) v[r] -= f * v[col];
    }
  }
  for (auto& v : *rhs) {
    for (int r = n - 1; r >= 0; --r) {
      double s = v[r];
      for (int c = r + 1; c < n; ++c) s -= m[r][c] * v[c];
      v[r] = s / m[r][r];
    }
  }
}

// A rational Bezier segment of degree `degree` from f(u) = (X, Y, W), its
// homogeneous coordinates; empty points when a weight is not positive (the
// caller splits further).
template <class F>
Bezier2 RationalFromHomogeneous(int degree, F f) {
  std::vector<double> nodes(degree + 1);
  std::vector<std::vector<double>> xyw(3, std::vector<double>(degree + 1));
  for (int k = 0; k <= degree; ++k) {
    nodes[k] = (1 - std::cos(std::numbers::pi * (k + 0.5) / (degree + 1))) / 2;
    const auto [x, y, w] = f(nodes[k]);
    xyw[0][k] = x, xyw[1][k] = y, xyw[2][k] = w;
  }
  InterpolateBernstein(nodes, &xyw, degree);
  Bezier2 c;
  const double w0 = xyw[2][0];
  for (int i = 0; i <= degree; ++i) {
    if (!(xyw[2][i] > 0) || !(w0 > 0)) return Bezier2{};
    c.points.push_back({xyw[0][i] / xyw[2][i], xyw[1][i] / xyw[2][i]});
    c.weights.push_back(xyw[2][i] / w0);
  }
  return c;
}

// --- The methods, each on one compatible pair (§4). Each returns a segment
// on [0, 1] in C1's parameter, or an empty one when it cannot be built there
// (the caller splits). ---

Bezier2 Ctc(const CompatiblePair& p) {  // §4.1: Greville nodes of a Bezier are i / d
  Bezier2 out = p.c1;
  const int d = p.c1.degree();
  for (int i = 0; i <= d; ++i) {
    const Point2 q = Evaluate(p.c2, MatchingParameter(p, static_cast<double>(i) / d));
    out.points[i] = Add(out.points[i], q);
  }
  return out;
}

// §4.2.1: a cubic through the end convolution points whose inner control
// points fit `m` uniformly sampled convolution points by least squares (m = 4
// interpolates them: BIC).
Bezier2 FittedCubic(const CompatiblePair& p, int m) {
  const Point2 q0 = ConvolutionPoint(p, 0), q3 = ConvolutionPoint(p, 1);
  double a11 = 0, a12 = 0, a22 = 0, rx1 = 0, ry1 = 0, rx2 = 0, ry2 = 0;
  for (int k = 1; k + 1 < m; ++k) {
    const double u = static_cast<double>(k) / (m - 1), v = 1 - u;
    const Point2 q = ConvolutionPoint(p, u);
    const double b1 = 3 * u * v * v, b2 = 3 * u * u * v;
    const double rx = q.x - v * v * v * q0.x - u * u * u * q3.x;
    const double ry = q.y - v * v * v * q0.y - u * u * u * q3.y;
    a11 += b1 * b1, a12 += b1 * b2, a22 += b2 * b2;
    rx1 += b1 * rx, ry1 += b1 * ry, rx2 += b2 * rx, ry2 += b2 * ry;
  }
  const double det = a11 * a22 - a12 * a12;
  Bezier2 out;
  out.points = {q0,
                {(a22 * rx1 - a12 * rx2) / det, (a22 * ry1 - a12 * ry2) / det},
                {(a11 * rx2 - a12 * rx1) / det, (a11 * ry2 - a12 * ry1) / det},
                q3};
  return out;
}

// §4.2.2: ds/dt by eq. 33 at a matched pair of parameters.
double MatchedSpeed(const CurveJet& j1, const CurveJet& j2) {
  return (j2.d1.x * j1.d2.y - j1.d2.x * j2.d1.y) / (j1.d1.x * j2.d2.y - j2.d2.x * j1.d1.y);
}

Bezier2 Hic(const CompatiblePair& p) {
  Point2 ends[2];
  Vector2 derivs[2];
  for (int e = 0; e < 2; ++e) {
    const CurveJet j1 = EvaluateJet(p.c1, e), j2 = EvaluateJet(p.c2, e);
    const double ds = MatchedSpeed(j1, j2);
    if (!std::isfinite(ds)) return Bezier2{};
    ends[e] = Add(j1.p, j2.p);
    derivs[e] = {j1.d1.x + j2.d1.x * ds, j1.d1.y + j2.d1.y * ds};
  }
  Bezier2 out;
  out.points = {ends[0],
                {ends[0].x + derivs[0].x / 3, ends[0].y + derivs[0].y / 3},
                {ends[1].x - derivs[1].x / 3, ends[1].y - derivs[1].y / 3},
                ends[1]};
  return out;
}

// §4.3: Q2 has C2's ends and its end tangents' crossing as middle point;
// s(t) = N / D by eq. 36 and the curve C1 + Q2(N / D), homogeneous:
// (W1 (C1 D^2 + Xq), W1 D^2), Xq = (D - N)^2 P0 + 2 N (D - N) P1 + N^2 P2.
Bezier2 Qac(const CompatiblePair& p) {
  const CurveJet e0 = EvaluateJet(p.c2, 0), e1 = EvaluateJet(p.c2, 1);
  const double den = Cross(e0.d1, e1.d1);
  if (den == 0) return Bezier2{};
  const double lambda = Cross(Sub(e1.p - Point2{}, e0.p - Point2{}), e1.d1) / den;
  const Point2 P0 = e0.p, P2 = e1.p;
  const Point2 P1 = {P0.x + lambda * e0.d1.x, P0.y + lambda * e0.d1.y};
  const double a = 2 * (P2.x - 2 * P1.x + P0.x), b = 2 * (P1.x - P0.x);
  const double c = 2 * (P2.y - 2 * P1.y + P0.y), d = 2 * (P1.y - P0.y);
  const int d1 = p.c1.degree();
  const int degree = p.c1.rational() ? 5 * d1 - 4 : 3 * d1 - 2;
  return RationalFromHomogeneous(degree, [&](double u) {
    const CurveJet j = EvaluateJet(p.c1, u);
    const double w1 = EvaluateWeight(p.c1, u);
    const double A = j.d1.x * w1 * w1, B = j.d1.y * w1 * w1;  // polynomial tangent
    const double N = d * A - b * B, D = a * B - c * A;
    const double k0 = (D - N) * (D - N), k1 = 2 * N * (D - N), k2 = N * N;
    const double xq = k0 * P0.x + k1 * P1.x + k2 * P2.x;
    const double yq = k0 * P0.y + k1 * P1.y + k2 * P2.y;
    return std::array<double, 3>{w1 * (j.p.x * D * D + xq), w1 * (j.p.y * D * D + yq), w1 * D * D};
  });
}

// §4.4.1: C1(t) + C2(t) on the pair's common [0, 1].
Bezier2 Lrc(const CompatiblePair& p) {
  const int d = std::max(p.c1.degree(), p.c2.degree());
  const Bezier2 a = Elevated(p.c1, d), b = Elevated(p.c2, d);
  bool proportional = true;  // then the weights stay those of C1
  const double ratio = b.weight(0) / a.weight(0);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    proportional &= std::fabs(b.weight(i) - ratio * a.weight(i)) <= 1e-14 * b.weight(i);
  }
  if (proportional) {
    Bezier2 out = a;
    for (std::size_t i = 0; i < a.points.size(); ++i) out.points[i] = Add(a.points[i], b.points[i]);
    return out;
  }
  return RationalFromHomogeneous(p.c1.degree() + p.c2.degree(), [&](double u) {
    const Point2 x1 = Evaluate(p.c1, u), x2 = Evaluate(p.c2, u);
    const double w1 = EvaluateWeight(p.c1, u), w2 = EvaluateWeight(p.c2, u);
    return std::array<double, 3>{w1 * w2 * (x1.x + x2.x), w1 * w2 * (x1.y + x2.y), w1 * w2};
  });
}

Bezier2 ApproximateSegment(CurveMethod method, const CompatiblePair& p) {
  switch (method) {
    case CurveMethod::kCtc:
      return Ctc(p);
    case CurveMethod::kLsc:
      return FittedCubic(p, 12);
    case CurveMethod::kBic:
      return FittedCubic(p, 4);
    case CurveMethod::kHic:
      return Hic(p);
    case CurveMethod::kQac:
      return Qac(p);
    default:
      return Lrc(p);  // also TMC's and SRC's spans
  }
}

double Estimate(CurveErrorMeasure m, const CompatiblePair& p, const Bezier2& a) {
  if (a.points.empty()) return kInf;
  return m == CurveErrorMeasure::kDistance ? DistanceDeviation(p, a, kEstimateSamples)
                                           : NormalDeviation(p, a, kEstimateSamples);
}

}  // namespace

const char* CurveMethodName(CurveMethod method) {
  switch (method) {
    case CurveMethod::kCtc:
      return "ctc";
    case CurveMethod::kLsc:
      return "lsc";
    case CurveMethod::kBic:
      return "bic";
    case CurveMethod::kHic:
      return "hic";
    case CurveMethod::kQac:
      return "qac";
    case CurveMethod::kLrc:
      return "lrc";
    case CurveMethod::kTmc:
      return "tmc";
    case CurveMethod::kSrc:
      return "src";
  }
  return "";
}

bool ParseCurveMethod(std::string_view name, CurveMethod* method) {
  for (CurveMethod m : kCurveMethods) {
    if (name == CurveMethodName(m)) {
      *method = m;
      return true;
    }
  }
  return false;
}

bool MeasureApplies(CurveMethod method, CurveErrorMeasure measure) {
  const bool reparametrized =
      method == CurveMethod::kLrc || method == CurveMethod::kTmc || method == CurveMethod::kSrc;
  return measure == CurveErrorMeasure::kDistance ? !reparametrized : method != CurveMethod::kQac;
}

double DistanceDeviation(const CompatiblePair& pair, const Bezier2& approx, int samples) {
  std::vector<Point2> c2(samples + 1);
  for (int j = 0; j <= samples; ++j) c2[j] = Evaluate(pair.c2, static_cast<double>(j) / samples);
  double worst = 0;
  for (int i = 0; i <= samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    const Point2 a = Evaluate(approx, u), b = Evaluate(pair.c1, u);
    const Point2 q{a.x - b.x, a.y - b.y};  // C~2(u), eq. 51
    int best = 0;
    for (int j = 1; j <= samples; ++j) {
      if (Dist2(q, c2[j]) < Dist2(q, c2[best])) best = j;
    }
    // Golden-section search for the nearest point of C2 next to the sample.
    double lo = std::max(0, best - 1) / static_cast<double>(samples);
    double hi = std::min(samples, best + 1) / static_cast<double>(samples);
    const double g = (std::sqrt(5.0) - 1) / 2;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = Dist2(q, Evaluate(pair.c2, x1)), f2 = Dist2(q, Evaluate(pair.c2, x2));
    for (int k = 0; k < 60 && hi - lo > 1e-15; ++k) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = Dist2(q, Evaluate(pair.c2, x1));
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = Dist2(q, Evaluate(pair.c2, x2));
      }
    }
    const double d2 = std::min({f1, f2, Dist2(q, c2[best])});
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

double NormalDeviation(const CompatiblePair& pair, const Bezier2& approx, int samples) {
  double worst = 0;
  for (int i = 0; i <= samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    const Vector2 t1 = EvaluateJet(pair.c1, u).d1;
    const Vector2 t2 = Sub(EvaluateJet(approx, u).d1, t1);  // C~2'(u)
    const double n1 = std::hypot(t1.x, t1.y), n2 = std::hypot(t2.x, t2.y);
    // C~2 standing still has no direction to compare: counted as the worst.
    if (!(n2 > 1e-14 * n1)) return std::asin(1.0);
    worst = std::max(worst, std::asin(std::min(1.0, std::fabs(Cross(t1, t2)) / (n1 * n2))));
  }
  return worst;
}

namespace {

struct Segment {
  Bezier2 curve;
  double error = 0;
  CompatiblePair source;
};

struct Run {
  const CurveConvolutionOptions& options;
  std::vector<Segment>* out;
  std::size_t budget;  // segments left

  Error TooMany() const {
    Error e{
        Status::kLimitExceeded,
        "more than " + std::to_string(options.max_segments) + " segments needed for the tolerance",
        {}};
    e.limit = Limit::kConvolutionSegments;
    return e;
  }
  static Error Cancelled() {
    return Error{Status::kCancelled, "the deadline passed while approximating the convolution", {}};
  }
};

// Algorithm 5.1 (§5.2.2) on one pair: approximate, estimate, else split C1 at
// u = 1/2 and C2 at its matching parameter, and recurse.
std::optional<Error> Subdivide(const CompatiblePair& p, int depth, Run* run) {
  if (run->options.deadline.Expired()) return run->Cancelled();
  const Bezier2 a = ApproximateSegment(run->options.method, p);
  const double e = Estimate(run->options.measure, p, a);
  if (e <= run->options.tolerance) {
    if (run->budget == 0) return run->TooMany();
    --run->budget;
    run->out->push_back({a, e, p});
    return std::nullopt;
  }
  if (depth >= 50) {
    return Error{Status::kPrecisionExceeded,
                 "the tolerance is not reached at 2^-50 of a compatible piece",
                 {}};
  }
  const double sm = MatchingParameter(p, 0.5);
  if (auto err = Subdivide(SubPair(p, 0, 0.5, 0, sm), depth + 1, run)) return err;
  return Subdivide(SubPair(p, 0.5, 1, sm, 1), depth + 1, run);
}

// s at N uniform parameters of a pair: eq. 27's roots (SRC), or (TMC) the
// discrete tangent field matching of eq. 44-45 over n = 8 (N - 1) + 1
// uniform samples of each curve, by dynamic programming over monotone j(i).
std::vector<double> SampledReparametrization(const CompatiblePair& p, int n_params, bool tmc) {
  std::vector<double> s(n_params);
  if (!tmc) {
    for (int k = 0; k < n_params; ++k) {
      s[k] = MatchingParameter(p, static_cast<double>(k) / (n_params - 1));
    }
    return s;
  }
  const int n = 8 * (n_params - 1) + 1;
  auto unit = [](Vector2 v) {
    const double l = std::hypot(v.x, v.y);
    return Vector2{v.x / l, v.y / l};
  };
  std::vector<Vector2> t1(n), t2(n);
  for (int i = 0; i < n; ++i) {
    t1[i] = unit(EvaluateJet(p.c1, static_cast<double>(i) / (n - 1)).d1);
    t2[i] = unit(EvaluateJet(p.c2, static_cast<double>(i) / (n - 1)).d1);
  }
  // best[i][j]: the largest sum over i' <= i with j(i) = j; from[i][j] the j(i - 1).
  std::vector<std::vector<double>> best(n, std::vector<double>(n, -kInf));
  std::vector<std::vector<int>> from(n, std::vector<int>(n, 0));
  auto score = [&](int i, int j) { return std::fabs(t1[i].x * t2[j].x + t1[i].y * t2[j].y); };
  best[0][0] = score(0, 0);
  for (int i = 1; i < n; ++i) {
    double run_max = -kInf;
    int arg = 0;
    for (int j = 0; j < n; ++j) {
      if (best[i - 1][j] > run_max) run_max = best[i - 1][j], arg = j;
      best[i][j] = run_max + score(i, j);
      from[i][j] = arg;
    }
  }
  std::vector<int> j_of(n);
  j_of[n - 1] = n - 1;
  for (int i = n - 1; i > 0; --i) j_of[i - 1] = from[i][j_of[i]];
  for (int k = 0; k < n_params; ++k) s[k] = static_cast<double>(j_of[8 * k]) / (n - 1);
  return s;
}

// Algorithm 4.2 for TMC and SRC: N = 2, 3, 5, 9, ... parameters until every
// span's C1 + C2(s(t)) has its normal deviation within the tolerance.
std::optional<Error> Reparametrize(const CompatiblePair& p, bool tmc, Run* run) {
  for (int spans = 1;; spans *= 2) {
    if (static_cast<std::size_t>(spans) > run->budget) return run->TooMany();
    const std::vector<double> s = SampledReparametrization(p, spans + 1, tmc);
    std::vector<Segment> segs;
    bool ok = true;
    for (int k = 0; k < spans && ok; ++k) {
      if (run->options.deadline.Expired()) return run->Cancelled();
      const double u0 = static_cast<double>(k) / spans, u1 = static_cast<double>(k + 1) / spans;
      const CompatiblePair sub = SubPair(p, u0, u1, s[k], std::max(s[k], s[k + 1]));
      const Bezier2 a = Lrc(sub);
      const double e = Estimate(run->options.measure, sub, a);
      ok = e <= run->options.tolerance;
      segs.push_back({a, e, sub});
    }
    if (ok) {
      run->budget -= segs.size();
      run->out->insert(run->out->end(), segs.begin(), segs.end());
      return std::nullopt;
    }
  }
}

// The segments of consecutive pairs as B-splines, a new curve wherever one
// pair's end is not the next one's start; each curve's segments raised to
// its highest degree.
void Join(const std::vector<std::vector<Segment>>& per_pair, CurveConvolution* out) {
  std::vector<Bezier2> chain;
  auto flush = [&] {
    if (chain.empty()) return;
    int degree = 0;
    for (const Bezier2& b : chain) degree = std::max(degree, b.degree());
    for (Bezier2& b : chain) b = Elevated(b, degree);
    out->curves.push_back(JoinSegments(chain));
    out->control_points += out->curves.back().points.size();
    out->segments += chain.size();
    chain.clear();
  };
  for (const std::vector<Segment>& segs : per_pair) {
    if (segs.empty()) continue;
    if (!chain.empty()) {
      const Point2 end = chain.back().points.back(), start = segs.front().curve.points.front();
      const double scale = std::max({1.0, std::fabs(end.x), std::fabs(end.y)});
      if (Dist2(end, start) > 1e-18 * scale * scale) flush();
    }
    for (const Segment& s : segs) {
      chain.push_back(s.curve);
      out->segment_curves.push_back(s.curve);
      out->sources.push_back(s.source);
      out->error = std::max(out->error, s.error);
    }
  }
  flush();
}

}  // namespace

Result<CurveConvolution> ApproximateConvolution(const std::vector<CompatiblePair>& pairs,
                                                const CurveConvolutionOptions& options) {
  if (!MeasureApplies(options.method, options.measure)) {
    return Error{
        Status::kMalformedText,
        std::string("the ") +
            (options.measure == CurveErrorMeasure::kDistance ? "distance" : "normal deviation") +
            " estimate does not apply to " + CurveMethodName(options.method) +
            " (Lee, Kim & Elber §5.2.1)",
        {}};
  }
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance)) {
    return Error{Status::kMalformedText, "the tolerance must be positive and finite", {}};
  }
  std::vector<std::vector<Segment>> per_pair(pairs.size());
  Run run{options, nullptr, options.max_segments};
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    run.out = &per_pair[i];
    const bool reparam = options.method == CurveMethod::kTmc || options.method == CurveMethod::kSrc;
    const std::optional<Error> err =
        reparam ? Reparametrize(pairs[i], options.method == CurveMethod::kTmc, &run)
                : Subdivide(pairs[i], 0, &run);
    if (err) return *err;
  }
  CurveConvolution out;
  Join(per_pair, &out);
  return out;
}

namespace {

// A ring's arcs and B-splines as B-splines, with where each is in its input.
struct CurvedPieceRef {
  BSpline2 curve;
  Location where;
  std::size_t segments = 0;
};

void CollectCurved(const CurvedRing& ring, int input, int ring_index,
                   std::vector<CurvedPieceRef>* out) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (ring[i].kind == CurvePiece::Kind::kLine) continue;
    const std::vector<Bezier2> segments = PieceSegments(ring[i]);
    out->push_back(
        {JoinSegments(segments), {input, ring_index, static_cast<int>(i)}, segments.size()});
  }
}

std::vector<CurvedPieceRef> CurvedPieces(const CurvedPolygon2& p, int input) {
  std::vector<CurvedPieceRef> out;
  CollectCurved(p.outer, input, Location::kOuterRing, &out);
  for (std::size_t h = 0; h < p.holes.size(); ++h) {
    CollectCurved(p.holes[h], input, static_cast<int>(h), &out);
  }
  return out;
}

}  // namespace

Result<CurveConvolution> ApproximateBoundaryConvolution(const CurvedPolygon2& a,
                                                        const CurvedPolygon2& b,
                                                        const CurveConvolutionOptions& options) {
  const std::vector<CurvedPieceRef> pa = CurvedPieces(a, 0), pb = CurvedPieces(b, 1);
  std::size_t sa = 0, sb = 0;
  for (const CurvedPieceRef& p : pa) sa += p.segments;
  for (const CurvedPieceRef& p : pb) sb += p.segments;
  if (sb != 0 && sa > options.max_segments / sb) {
    Error e{Status::kLimitExceeded,
            std::to_string(sa) + " x " + std::to_string(sb) +
                " curved Bezier segments to pair, more than the " +
                std::to_string(options.max_segments) + " segments allowed",
            {}};
    e.limit = Limit::kConvolutionSegments;
    return e;
  }
  std::vector<CompatiblePair> pairs;
  for (const CurvedPieceRef& p : pa) {
    for (const CurvedPieceRef& q : pb) {
      if (options.deadline.Expired()) {
        return Error{Status::kCancelled, "the deadline passed while pairing the curves", {}};
      }
      Result<std::vector<CompatiblePair>> r = CompatibleSubdivision(p.curve, q.curve);
      if (!r.ok()) {
        Error e = r.error();
        e.locations = {e.locations.empty() || e.locations[0].input == 0 ? p.where : q.where};
        return e;
      }
      pairs.insert(pairs.end(), r.value().begin(), r.value().end());
    }
  }
  return ApproximateConvolution(pairs, options);
}

}  // namespace cspace::geometry
