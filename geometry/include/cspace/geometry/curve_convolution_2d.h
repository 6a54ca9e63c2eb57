#pragma once
// Convolution curves of two planar freeform curves and their approximation
// by (rational) B-splines: Lee, Kim & Elber, "Polynomial/Rational
// Approximation of Minkowski Sum Boundary Curves" (1998). §3.1-3.2 give the
// compatible subdivision (pieces whose normals match), §4 the eight
// approximation methods, §5.2.1 the two error estimates and §5.2.2
// Algorithm 5.1, the subdivision that drives an approximation below a
// tolerance.
//
// The convolution of C1(t) and C2(s) is C1(t) + C2(s(t)) where the tangents
// C1'(t) and C2'(s(t)) are parallel (eq. 2-4); it is not rational in general
// (§2.2), hence the approximations. These are approximations in the seed's
// sense, not conservative bounds: each method's error is its estimate (a
// sampled distance or normal deviation), as in the seed's Figs. 29-31.

#include <cstddef>
#include <string_view>
#include <vector>

#include "cspace/geometry/bspline_2d.h"
#include "cspace/geometry/curved_polygon_2d.h"
#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"

namespace cspace::geometry {

// The seed's eight methods (§4.1-4.4).
enum class CurveMethod {
  kCtc,  // control points of C1 translated by matched points of C2 (§4.1)
  kLsc,  // least-squares cubic through sampled convolution points (§4.2.1)
  kBic,  // cubic interpolating four convolution points (§4.2.1)
  kHic,  // cubic Hermite from end points and eq. 33's derivatives (§4.2.2)
  kQac,  // C1(t) + Q2(s(t)), Q2 a quadratic approximation of C2 (§4.3, eq. 36-37)
  kLrc,  // C1(t) + C2(s(t)) with s linear (§4.4.1, eq. 41)
  kTmc,  // s piecewise linear from tangent field matching (§4.4.2, eq. 44-45)
  kSrc,  // s piecewise linear through eq. 27's roots at samples (§4.4.3, eq. 47-48)
};
inline constexpr CurveMethod kCurveMethods[] = {
    CurveMethod::kCtc, CurveMethod::kLsc, CurveMethod::kBic, CurveMethod::kHic,
    CurveMethod::kQac, CurveMethod::kLrc, CurveMethod::kTmc, CurveMethod::kSrc};

// "ctc", "lsc", ...; and back (false for an unknown name).
const char* CurveMethodName(CurveMethod method);
bool ParseCurveMethod(std::string_view name, CurveMethod* method);

// §5.2.1's two estimates. Distance sampling (eq. 53) measures how far
// C~2(t) = approx(t) - C1(t) strays from the trace of C2; it vanishes for
// LRC, TMC and SRC, whose C~2 is C2 reparametrized. Normal deviation (eq. 54-
// 55) is the angle between C1'(t) and C~2'(t); it vanishes for QAC. So
// distance applies to CTC, LSC, BIC, HIC and QAC, normal deviation to all
// but QAC, as in the seed's tables.
enum class CurveErrorMeasure { kDistance, kNormalDeviation };
bool MeasureApplies(CurveMethod method, CurveErrorMeasure measure);

// Two Bezier segments on [0, 1] with matching tangents: for every u there is
// one s (increasing in u) with C1'(u) parallel to C2'(s) and the tangents of
// the original curves pointing the same way; s(0) = 0 and s(1) = 1. Each
// turns by at most 0.9 pi, with curvature of one sign (§3.1-3.2: compatible
// curve segments, Def. 3.2). A piece of a clockwise-turning curve is
// reversed, so both pieces' angles increase with their parameters.
struct CompatiblePair {
  Bezier2 c1, c2;
};

// The compatible subdivision of two valid curves (§3.1-3.2): each is cut into
// Bezier segments, these at inflections (sign changes of the curvature,
// found by sampling and bisection) and until each turns by at most 0.9 pi;
// then every piece of C1 is paired with every piece of C2 over the tangent
// directions both have, each restricted to them (bisection on the tangent
// angle). Pieces of zero curvature and corners between segments match single
// points of the other curve (translated copies, exact): they are not part of
// the output. Pairs come in C1's order.
// Errors: ValidateBSpline's; kMalformedText for a curve that is not regular
// (a vanishing derivative). Cost: O((n1 + n2) d^2 k + n1 n2) for k = 64
// samples a segment.
Result<std::vector<CompatiblePair>> CompatibleSubdivision(const BSpline2& c1, const BSpline2& c2);

// s(u) of a compatible pair: the root of eq. 27, <N1(u), C2'(s)> = 0, in
// [0, 1] (bracketed, to about 1e-15). And the convolution point C1(u) +
// C2(s(u)) (eq. 28). O(d^2) per iteration, at most 100 iterations.
double MatchingParameter(const CompatiblePair& pair, double u);
Point2 ConvolutionPoint(const CompatiblePair& pair, double u);

struct CurveConvolutionOptions {
  CurveMethod method = CurveMethod::kLsc;
  CurveErrorMeasure measure = CurveErrorMeasure::kDistance;
  // Distance (in the curves' units) or angle (radians): > 0.
  double tolerance = 1e-3;
  // Segments of the output over all pairs (kLimitExceeded past it).
  std::size_t max_segments = std::size_t{1} << 16;
  Deadline deadline;  // checked before every estimate (kCancelled)
};

struct CurveConvolution {
  // The approximation as B-splines (JoinSegments form), one per run of pairs
  // that join end to start.
  std::vector<BSpline2> curves;
  std::size_t control_points = 0;  // over all curves: the seed's count
  std::size_t segments = 0;        // Bezier segments over all curves
  // Per segment, in order: the segment (on [0, 1]) and the part of the pair it
  // approximates (for TMC and SRC, C2's part is the span's s range).
  std::vector<Bezier2> segment_curves;
  std::vector<CompatiblePair> sources;
  double error = 0.0;  // the largest estimate over the segments, <= tolerance
};

// The convolution of the pairs approximated by options.method until the
// estimate options.measure is at most options.tolerance on every segment.
// CTC, LSC, BIC, HIC, QAC and LRC run Algorithm 5.1 (§5.2.2): approximate,
// estimate, and on failure split C1 at u = 1/2 and C2 at its matching s.
// TMC and SRC run Algorithm 4.2: s(t) linear on N - 1 uniform spans, N = 2,
// 3, 5, 9, ... until the estimate holds (TMC's s from eq. 44-45's discrete
// matching of 8 (N - 1) + 1 tangents a curve, SRC's from eq. 27's roots).
// Every segment's ends are convolution points.
// Degrees (Table 1, d1, d2 the pieces' degrees): CTC d1 (C1's weights), LSC,
// BIC and HIC 3, QAC 3 d1 - 2 (rational 5 d1 - 4), LRC, TMC and SRC
// max(d1, d2) (rational: d1 + d2, or max(d1, d2) when the weights are
// proportional, as for two arcs of one angle). A run's segments are raised
// to one degree.
// Errors: kMalformedText when the measure does not apply to the method
// (MeasureApplies) or the tolerance is not positive; kLimitExceeded
// (Limit::kConvolutionSegments) past max_segments; kPrecisionExceeded when a
// segment cannot be split further (below about 2^-50 of its pair);
// kCancelled (options.deadline).
// Cost: O(segments x samples x d^2) per estimate; samples = 64.
Result<CurveConvolution> ApproximateConvolution(const std::vector<CompatiblePair>& pairs,
                                                const CurveConvolutionOptions& options);

// The convolution of two regions' boundaries (rings of pieces, outer rings
// counter-clockwise, holes clockwise: ValidateCurvedPolygon's form), where
// both are curved: every arc or B-spline piece of a against every one of b,
// by CompatibleSubdivision, then ApproximateConvolution over all the pairs
// (in a's order). The rest of the convolution is exact and not in the
// result: a line piece, and a corner between two pieces, matches single
// points of the other boundary, so its part is a translated copy of a piece
// (§3.3.2's rules), as CompatibleSubdivision leaves it out. The curves are
// the untrimmed convolution (§3): the Minkowski sum's boundary lies on them
// and on those copies, not the other way round.
// Errors: ApproximateConvolution's, and CompatibleSubdivision's naming the
// piece (Location: input 0 or 1, ring, vertex = the piece);
// kLimitExceeded (Limit::kConvolutionSegments) when the Bezier segments of
// a's curved pieces times b's exceed options.max_segments.
// Cost: O(s1 s2 k d^2) for s1, s2 curved segments (k = 64 samples), plus
// ApproximateConvolution's.
Result<CurveConvolution> ApproximateBoundaryConvolution(const CurvedPolygon2& a,
                                                        const CurvedPolygon2& b,
                                                        const CurveConvolutionOptions& options);

// §5.2.1's estimates of one segment `approx` (on [0, 1], C1's parameter) of
// a pair, over `samples` + 1 uniform parameters: the largest distance from
// C~2(u) to the trace of C2 (each projected onto C2: nearest of the samples,
// then golden-section search), and the largest angle in radians between
// C1'(u) and C~2'(u). O(samples^2 d^2).
double DistanceDeviation(const CompatiblePair& pair, const Bezier2& approx, int samples);
double NormalDeviation(const CompatiblePair& pair, const Bezier2& approx, int samples);

}  // namespace cspace::geometry
