// cspace-bench curve-methods: the seed's Figs. 29-31 (Lee, Kim & Elber,
// §5.2.3) on our curves. For each curve pair, each of the eight methods
// under Algorithm 5.1 (Algorithm 4.2 for TMC and SRC) and each tolerance:
// the control points of the approximated convolution curve, and the time it
// took. Every entry is checked in the same run: each output segment's §5.2.1
// estimate recomputed at 16 x the samples is within 1.01 x the tolerance,
// and its ends are convolution points. For the two arcs the seed's own
// Fig. 31 counts are printed beside ours.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bench.h"
#include "cspace/geometry/curve_convolution_2d.h"
#include "seed_curves.h"

namespace cspace::bench {
namespace {

using geometry::CurveErrorMeasure;
using geometry::CurveMethod;

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kDistances[] = {1, 0.1, 0.01, 0.001, 0.0001};
constexpr double kAngles[] = {10, 5, 3, 1, 0.5};

// The seed's Fig. 31 (two exact circular arcs), as printed: rows are the
// tolerances above, columns CTC LSC BIC HIC QAC (distance) and CTC LSC BIC
// HIC LRC TMC SRC (normal deviation); -1 where the seed has no entry.
constexpr int kFig31Distance[5][8] = {{3, 3, 3, 4, 7, -1, -1, -1},
                                      {5, 3, 3, 7, 7, -1, -1, -1},
                                      {13, 5, 5, 7, 21, -1, -1, -1},
                                      {33, 8, 9, 13, 35, -1, -1, -1},
                                      {129, 16, 17, 25, 56, -1, -1, -1}};
constexpr int kFig31Normal[5][8] = {{9, 4, 3, 7, -1, 3, 3, 3},
                                    {17, 4, 4, 7, -1, 3, 3, 3},
                                    {17, 6, 6, 13, -1, 3, 3, 3},
                                    {65, 8, 9, 13, -1, 3, 3, 3},
                                    {129, 10, 11, 19, -1, 3, 3, 3}};

bool Check(const geometry::CurveConvolution& r, const geometry::CurveConvolutionOptions& o) {
  for (std::size_t i = 0; i < r.sources.size(); ++i) {
    const auto& src = r.sources[i];
    const auto& seg = r.segment_curves[i];
    const double dense = o.measure == CurveErrorMeasure::kDistance
                             ? geometry::DistanceDeviation(src, seg, 1024)
                             : geometry::NormalDeviation(src, seg, 1024);
    const geometry::Point2 a = geometry::Evaluate(src.c1, 0), b = geometry::Evaluate(src.c2, 0);
    const geometry::Point2 c = geometry::Evaluate(src.c1, 1), d = geometry::Evaluate(src.c2, 1);
    const double e0 =
        std::hypot(seg.points.front().x - a.x - b.x, seg.points.front().y - a.y - b.y);
    const double e1 = std::hypot(seg.points.back().x - c.x - d.x, seg.points.back().y - c.y - d.y);
    if (!(dense <= 1.01 * o.tolerance) || e0 > 1e-9 || e1 > 1e-9) return false;
  }
  return true;
}

int Table(const testing::CurvePair& cp, const std::vector<geometry::CompatiblePair>& pairs,
          CurveErrorMeasure measure) {
  const bool distance = measure == CurveErrorMeasure::kDistance;
  std::printf("\n%s, %s:\n%-8s", cp.name.c_str(),
              distance ? "distance eps_d" : "normal deviation eps_n (degrees)", "eps");
  for (CurveMethod m : geometry::kCurveMethods) {
    if (geometry::MeasureApplies(m, measure)) std::printf(" %12s", geometry::CurveMethodName(m));
  }
  std::printf("\n");
  int status = 0;
  for (int row = 0; row < 5; ++row) {
    const double tol = distance ? kDistances[row] : kAngles[row] * kDeg;
    std::printf("%-8g", distance ? kDistances[row] : kAngles[row]);
    for (int col = 0; col < 8; ++col) {
      const CurveMethod m = geometry::kCurveMethods[col];
      if (!geometry::MeasureApplies(m, measure)) continue;
      geometry::CurveConvolutionOptions o;
      o.method = m, o.measure = measure, o.tolerance = tol;
      geometry::Result<geometry::CurveConvolution> r = geometry::ApproximateConvolution(pairs, o);
      const double seconds =
          TimePerRun([&] { r = geometry::ApproximateConvolution(pairs, o); }, 0.02);
      if (!r.ok() || !Check(r.value(), o)) {
        std::printf(" %12s", r.ok() ? "WRONG" : geometry::StatusName(r.error().status));
        status = 1;
        continue;
      }
      char cell[32];
      const int seed =
          cp.name == "arcs" ? (distance ? kFig31Distance : kFig31Normal)[row][col] : -1;
      if (seed >= 0) {
        std::snprintf(cell, sizeof cell, "%zu(%d)%.2gms", r.value().control_points, seed,
                      1e3 * seconds);
      } else {
        std::snprintf(cell, sizeof cell, "%zu %.2gms", r.value().control_points, 1e3 * seconds);
      }
      std::printf(" %12s", cell);
    }
    std::printf("\n");
  }
  return status;
}

}  // namespace

int RunCurveMethods() {
  std::printf(
      "curve-methods: control points of the approximated convolution curve (Figs. 29-31 form)\n"
      "and time per approximation; for the arcs the seed's Fig. 31 count in parentheses.\n"
      "Each entry checked: §5.2.1 estimate at 16x samples <= 1.01 tol, ends on the curve.\n");
  int status = 0;
  for (const testing::CurvePair& cp : testing::SeedCurvePairs()) {
    const auto pairs = geometry::CompatibleSubdivision(cp.c1, cp.c2);
    if (!pairs.ok()) {
      std::printf("%s: %s\n", cp.name.c_str(), pairs.error().message.c_str());
      status = 1;
      continue;
    }
    std::printf("\n%s: %zu compatible pairs\n", cp.name.c_str(), pairs.value().size());
    status |= Table(cp, pairs.value(), CurveErrorMeasure::kDistance);
    status |= Table(cp, pairs.value(), CurveErrorMeasure::kNormalDeviation);
  }
  return status;
}

}  // namespace cspace::bench
