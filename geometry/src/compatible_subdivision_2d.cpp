// Compatible subdivision and normal matching of two freeform curves: Lee,
// Kim & Elber, "Polynomial/Rational Approximation of Minkowski Sum Boundary
// Curves", §3.1-3.2 (Gauss maps of curve segments, Def. 3.2) and eq. 27.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cspace/geometry/curve_convolution_2d.h"

namespace cspace::geometry {
namespace {

constexpr int kSamples = 64;  // per Bezier segment, to find inflections

double Cross(Vector2 a, Vector2 b) { return a.x * b.y - a.y * b.x; }
double Dot(Vector2 a, Vector2 b) { return a.x * b.x + a.y * b.y; }

// The signed angle from a to b, in (-pi, pi].
double AngleFrom(Vector2 a, Vector2 b) { return std::atan2(Cross(a, b), Dot(a, b)); }

// A piece of one input curve with curvature of one sign, turning by at most
// 0.9 pi: its tangent angle runs monotonically from `start` by `turn` (signed).
struct Piece {
  Bezier2 curve;
  Vector2 t0;          // tangent at u = 0
  double start = 0.0;  // atan2 of t0
  double turn = 0.0;   // signed turning over [0, 1]
};

// The angle turned from u = 0 to u (the piece turns by less than pi, so the
// signed angle between the tangents is the turning itself).
double TurnAt(const Piece& p, double u) { return AngleFrom(p.t0, EvaluateJet(p.curve, u).d1); }

Piece MakePiece(Bezier2 curve) {
  Piece p;
  p.curve = std::move(curve);
  p.t0 = EvaluateJet(p.curve, 0).d1;
  p.start = std::atan2(p.t0.y, p.t0.x);
  p.turn = TurnAt(p, 1);
  return p;
}

// The parameter where the piece has turned by `turn` (between 0 and p.turn).
double ParameterAtTurn(const Piece& p, double turn) {
  if (turn == 0) return 0;
  if (turn == p.turn) return 1;
  double lo = 0, hi = 1;
  const double sign = p.turn > 0 ? 1.0 : -1.0;
  for (int i = 0; i < 64 && hi - lo > 1e-16; ++i) {
    const double mid = (lo + hi) / 2;
    (sign * TurnAt(p, mid) < sign * turn ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// Cuts [u0, u1] of a segment of one curvature sign into pieces that turn by
// at most 0.9 pi each, at equal turning (interpolated between kSamples
// samples, each turning by far less than the slack).
void AddConvexPieces(const Bezier2& segment, double u0, double u1, std::vector<Piece>* out) {
  std::vector<double> turned(kSamples + 1, 0.0);
  Vector2 prev = EvaluateJet(segment, u0).d1;
  for (int k = 1; k <= kSamples; ++k) {
    const Vector2 t = EvaluateJet(segment, u0 + (u1 - u0) * k / kSamples).d1;
    turned[k] = turned[k - 1] + std::fabs(AngleFrom(prev, t));
    prev = t;
  }
  const double total = turned.back();
  if (total < 1e-12) return;  // a straight piece: it matches a single point
  const int parts = static_cast<int>(std::ceil(total / (std::numbers::pi * 0.9)));
  double a = u0;
  for (int part = 1, k = 1; part <= parts; ++part) {
    double b = u1;
    if (part < parts) {
      const double goal = total * part / parts;
      while (turned[k] < goal) ++k;
      const double f = (goal - turned[k - 1]) / (turned[k] - turned[k - 1]);
      b = u0 + (u1 - u0) * (k - 1 + f) / kSamples;
    }
    if (b > a) out->push_back(MakePiece(SubCurve(segment, a, b)));
    a = b;
  }
}

double CurvatureSign(const Bezier2& c, double u) {
  const CurveJet j = EvaluateJet(c, u);
  return Cross(j.d1, j.d2);
}

// The pieces of one curve: its Bezier segments cut at inflections.
Result<std::vector<Piece>> Pieces(const BSpline2& curve, int input_id) {
  std::vector<Piece> out;
  for (const Bezier2& seg : BezierSegments(curve)) {
    double from = 0;
    double prev_u = 0, prev_k = CurvatureSign(seg, 0);
    for (int k = 0; k <= kSamples; ++k) {
      const double u = static_cast<double>(k) / kSamples;
      const CurveJet j = EvaluateJet(seg, u);
      if (!(std::hypot(j.d1.x, j.d1.y) > 0)) {
        return Error{Status::kMalformedText,
                     "the curve is not regular (its derivative vanishes)",
                     {Location{input_id, Location::kOuterRing, -1}}};
      }
      const double kappa = Cross(j.d1, j.d2);
      if (k > 0 && ((kappa > 0 && prev_k < 0) || (kappa < 0 && prev_k > 0))) {
        double lo = prev_u, hi = u;  // an inflection in between: bisect
        for (int i = 0; i < 60; ++i) {
          const double mid = (lo + hi) / 2;
          ((CurvatureSign(seg, mid) > 0) == (prev_k > 0) ? lo : hi) = mid;
        }
        AddConvexPieces(seg, from, lo, &out);
        from = lo;
      }
      if (kappa != 0) prev_k = kappa;
      prev_u = u;
    }
    AddConvexPieces(seg, from, 1, &out);
  }
  return out;
}

// The piece restricted to the tangent angles [lo, hi] (absolute, lo < hi,
// within the piece's range), oriented so its angle increases with u when
// `increasing`.
Bezier2 Restricted(const Piece& p, double lo, double hi, bool increasing) {
  double a = ParameterAtTurn(p, lo - p.start), b = ParameterAtTurn(p, hi - p.start);
  if (a > b) std::swap(a, b);
  Bezier2 c = SubCurve(p.curve, a, b);
  return (p.turn > 0) == increasing ? c : Reversed(std::move(c));
}

}  // namespace

Result<std::vector<CompatiblePair>> CompatibleSubdivision(const BSpline2& c1, const BSpline2& c2) {
  for (int id = 0; id < 2; ++id) {
    const Result<BSpline2> v = ValidateBSpline(id == 0 ? c1 : c2, id);
    if (!v.ok()) return v.error();
  }
  Result<std::vector<Piece>> p1 = Pieces(c1, 0);
  if (!p1.ok()) return p1.error();
  Result<std::vector<Piece>> p2 = Pieces(c2, 1);
  if (!p2.ok()) return p2.error();
  std::vector<CompatiblePair> out;
  for (const Piece& a : p1.value()) {
    const double a_lo = a.start + std::min(0.0, a.turn), a_hi = a.start + std::max(0.0, a.turn);
    for (const Piece& b : p2.value()) {
      // The pieces' angle ranges are within 0.9 pi of their start angles in
      // (-pi, pi]: shifts by -4 pi to 4 pi line them up.
      for (int k = -2; k <= 2; ++k) {
        const double shift = 2 * std::numbers::pi * k;
        const double b_lo = b.start + std::min(0.0, b.turn) + shift;
        const double b_hi = b.start + std::max(0.0, b.turn) + shift;
        const double lo = std::max(a_lo, b_lo), hi = std::min(a_hi, b_hi);
        if (!(hi - lo > 1e-12)) continue;
        Piece bs = b;
        bs.start += shift;
        out.push_back({Restricted(a, lo, hi, true), Restricted(bs, lo, hi, true)});
      }
    }
  }
  return out;
}

double MatchingParameter(const CompatiblePair& pair, double u) {
  // f(s) = cross(C1'(u), C2'(s)) changes sign once on [0, 1]: the pair's
  // tangents turn by less than pi and C1'(u) lies between C2'(0) and C2'(1).
  const Vector2 t = EvaluateJet(pair.c1, u).d1;
  auto f = [&](double s) { return Cross(t, EvaluateJet(pair.c2, s).d1); };
  double lo = 0, hi = 1, flo = f(0), fhi = f(1);
  if (flo == 0) return 0;
  if (fhi == 0) return 1;
  if ((flo > 0) == (fhi > 0)) return std::fabs(flo) < std::fabs(fhi) ? 0 : 1;  // rounding at an end
  // Illinois regula falsi, bisecting when it stalls.
  int side = 0;
  for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
    double s = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(s > lo && s < hi) || i % 8 == 7) s = (lo + hi) / 2;
    const double fs = f(s);
    if (fs == 0) return s;
    if ((fs > 0) == (flo > 0)) {
      lo = s, flo = fs;
      if (side == -1) fhi /= 2;
      side = -1;
    } else {
      hi = s, fhi = fs;
      if (side == 1) flo /= 2;
      side = 1;
    }
  }
  return (lo + hi) / 2;
}

Point2 ConvolutionPoint(const CompatiblePair& pair, double u) {
  const Point2 a = Evaluate(pair.c1, u);
  const Point2 b = Evaluate(pair.c2, MatchingParameter(pair, u));
  return {a.x + b.x, a.y + b.y};
}

}  // namespace cspace::geometry
