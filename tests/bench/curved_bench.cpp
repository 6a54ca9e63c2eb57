// cspace-bench curved: polygon (+) disk as our conservative polygon
// (ConservativePolygon) against Clipper 6.4's round offset and CGAL's
// approximated_offset_2, at the same tolerance, in the same run.
//
// Every case checks ours: points of the exact sum (circles about the
// vertices, offsets of the edges) lie inside or on it, and its area is at
// least the exact area's lower bound. Area errors are relative to a
// reference, ours at a finer tolerance, whose area A_ref is within its
// perimeter x bound above the exact one: "-" means inside the exact sum.
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench.h"
#include "cgal_offset_oracle.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/offset_pieces_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/rounded_shape_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using geometry::Point2;
using geometry::PolygonWithHoles;

struct Case {
  std::string name;
  PolygonWithHoles polygon;
};

std::vector<Case> Suite() {
  std::mt19937_64 rng(7);
  std::vector<Case> out;
  out.push_back({"comb", testing::Comb(20, 0.02, 0.5, 0.02)});
  out.push_back({"star", testing::RandomStar(rng, 200, 1, 0.3, {0, 0}, 0.6)});
  out.push_back({"spiral", testing::Spiral(4, 60, 0.1)});
  out.push_back({"star", testing::RandomStar(rng, 2000, 1, 0.3, {0, 0}, 0.7)});
  out.push_back({"convex", testing::RegularPolygon(4096, 1, {0, 0})});
  out.push_back({"star", testing::RandomStar(rng, 10000, 1, 0.3, {0, 0}, 0.7)});
  out.push_back({"convex", testing::RegularPolygon(10000, 1, {0, 0})});
  return out;
}

// Points of the exact polygon (+) disk that lie outside ours: circles of
// radius r about up to 400 vertices (16 points each) and offsets of as
// many edges along their outward normals.
int OutsidePoints(const PolygonWithHoles& core, double r, const PolygonWithHoles& ours) {
  const geometry::Ring& ring = core.outer;
  const std::size_t step = std::max<std::size_t>(1, ring.size() / 400);
  int outside = 0;
  auto check = [&](const Point2& p) {
    if (geometry::LocatePoint(p, ours.outer) == geometry::PointLocation::kOutside) ++outside;
  };
  for (std::size_t i = 0; i < ring.size(); i += step) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    for (int k = 0; k < 16; ++k) {
      const double t = 2 * std::numbers::pi * (k + 0.5) / 16;
      check({a.x + r * std::cos(t), a.y + r * std::sin(t)});
    }
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    check({(a.x + b.x) / 2 + r * (b.y - a.y) / len, (a.y + b.y) / 2 - r * (b.x - a.x) / len});
  }
  return outside;
}

struct ClipperResult {
  double seconds = 0, area = 0;
  std::size_t vertices = 0;
};

// Clipper 6.4: round joins, arc tolerance eps, on integers at 2^30 / size.
ClipperResult ClipperRoundOffset(const PolygonWithHoles& p, double r, double eps, double size) {
  const double scale = 0x1p30 / size;
  ClipperLib::Path path;
  for (const Point2& v : p.outer) {
    path.push_back({static_cast<ClipperLib::cInt>(std::llround(v.x * scale)),
                    static_cast<ClipperLib::cInt>(std::llround(v.y * scale))});
  }
  ClipperResult out;
  ClipperLib::Paths solution;
  out.seconds = TimePerRun(
      [&] {
        ClipperLib::ClipperOffset offset;
        offset.ArcTolerance = eps * scale;
        offset.AddPath(path, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
        solution.clear();
        offset.Execute(solution, r * scale);
      },
      0.3);
  for (const ClipperLib::Path& s : solution) {
    out.area += ClipperLib::Area(s) / (scale * scale);
    out.vertices += s.size();
  }
  return out;
}

}  // namespace

// Ours as lines and exact arcs (OffsetUnionPieces from the polygon at
// `coarse`): within their own bound whatever the polygon's.
struct ArcsResult {
  double seconds = 0, area = 0;
  geometry::OffsetPieces pieces;
  bool ok = false;
};

ArcsResult OursAsArcs(const geometry::RoundedShape2& shape, double coarse, double eps) {
  ArcsResult out;
  const double magnitude = geometry::ShapeMagnitude(shape);
  const std::vector<geometry::RoundedShape2> offsets = {shape};
  out.seconds = TimePerRun(
      [&] {
        auto q = geometry::OffsetUnionPieces(offsets, eps, coarse, magnitude);
        out.ok = q.ok();
        if (out.ok) out.pieces = std::move(q).value();
      },
      0.3);
  if (!out.ok) return out;
  for (const geometry::CurvedPolygon2& c : out.pieces.polygons) {
    out.area += geometry::CurvedRingArea(c.outer);
    for (const geometry::CurvedRing& h : c.holes) out.area += geometry::CurvedRingArea(h);
  }
  out.ok = out.pieces.bound <= eps;
  return out;
}

int RunCurved() {
  // The reference's tolerance: 1e-7 x size, 1e-5 above 2000 vertices (finer
  // arcs on 5000 needle tips cross past the arrangement's budget).
  constexpr double kTolerance = 1e-3, kRadius = 0.02;
  std::printf(
      "curved: polygon (+) disk of radius %.2f x size at tolerance %.0e x size: ours "
      "(ConservativePolygon) vs Clipper 6.4 round offset and CGAL approximated_offset_2 (up to "
      "2000 "
      "vertices)\n",
      kRadius, kTolerance);
  std::printf("%-8s %6s %9s %8s %10s %9s %8s %10s %9s %10s %8s %8s %9s %8s %8s %10s %8s %s\n",
              "case", "n", "ours ms", "ours out", "ours area", "Clip ms", "Clip out", "Clip area",
              "CGAL ms", "CGAL area", "CGAL/us", "Clip/us", "ref +-", "arcs ms", "pcs/n",
              "arcs area", "arcs bnd", "ok");
  int failures = 0;
  for (const Case& c : Suite()) {
    const auto valid = geometry::ValidatePolygon(c.polygon);
    if (!valid.ok()) {
      std::printf("%s: invalid input: %s\n", c.name.c_str(), valid.error().message.c_str());
      return 1;
    }
    const PolygonWithHoles& p = valid.value();
    const geometry::Box2 box = geometry::BoundingBox(p.outer);
    const double size = std::max(box.x1 - box.x0, box.y1 - box.y0);
    const double r = kRadius * size, eps = kTolerance * size;
    const geometry::RoundedShape2 shape = geometry::MakeRoundedPolygon(p, r);

    geometry::ConservativePolygon2 ours;
    bool ok = true;
    const double ours_s = TimePerRun(
        [&] {
          auto q = geometry::ConservativePolygon(shape, eps, 0, {}, 0);
          ok = q.ok();
          if (ok) ours = std::move(q).value();
        },
        0.3);
    const double reference = p.outer.size() <= 2000 ? 1e-7 : 1e-5;
    auto ref = geometry::ConservativePolygon(shape, reference * size, 0, {}, 0);
    if (!ok || !ref.ok()) {
      std::printf("%-8s %6zu failed\n", c.name.c_str(), p.outer.size());
      ++failures;
      continue;
    }
    const double a_ref = geometry::Area(ref.value().polygon);
    const double exact_lo =
        a_ref - geometry::Perimeter(ref.value().polygon.outer) * ref.value().bound;
    const double a_ours = geometry::Area(ours.polygon);
    // As arcs, from the polygon at r / 16 or the tolerance, the coarser.
    const ArcsResult arcs = OursAsArcs(shape, std::max(eps, r / 16), eps);
    const bool correct = a_ours >= exact_lo && ours.bound <= eps &&
                         OutsidePoints(p, r, ours.polygon) == 0 && arcs.ok &&
                         arcs.area >= exact_lo && arcs.area <= a_ours;
    failures += correct ? 0 : 1;

    const ClipperResult clip = ClipperRoundOffset(p, r, eps, size);
    char cgal_ms[32] = "-", cgal_ratio[32] = "-", cgal_area[32] = "-";
    if (p.outer.size() <= 2000) {
      const testing::OracleOffset cgal = testing::CgalApproximatedOffset(p, r, eps);
      std::snprintf(cgal_ms, sizeof cgal_ms, "%.1f", 1e3 * cgal.seconds);
      std::snprintf(cgal_ratio, sizeof cgal_ratio, "%.0fx", cgal.seconds / ours_s);
      std::snprintf(cgal_area, sizeof cgal_area, "%+.2e", (cgal.area - a_ref) / a_ref);
    }
    const double per_vertex = static_cast<double>(arcs.pieces.arcs + arcs.pieces.lines) /
                              static_cast<double>(p.outer.size());
    std::printf(
        "%-8s %6zu %9.2f %8zu %+10.2e %9.2f %8zu %+10.2e %9s %10s %8s %7.2fx %9.1e %8.2f %8.2f "
        "%+10.2e %8.1e %s\n",
        c.name.c_str(), p.outer.size(), 1e3 * ours_s, ours.polygon.outer.size(),
        (a_ours - a_ref) / a_ref, 1e3 * clip.seconds, clip.vertices, (clip.area - a_ref) / a_ref,
        cgal_ms, cgal_area, cgal_ratio, clip.seconds / ours_s, (a_ref - exact_lo) / a_ref,
        1e3 * arcs.seconds, per_vertex, (arcs.area - a_ref) / a_ref, arcs.pieces.bound,
        correct ? "yes" : "NO");
    std::fflush(stdout);
  }
  std::printf(
      "area: (A - A_ref) / A_ref, A_ref ours at 1e-7 x size (1e-5 above 2000 vertices); the "
      "exact area is below A_ref by at most its perimeter x bound (ref +-, relative); ok: ours "
      "contains sampled points of the exact sum and its area is at least the exact one's lower "
      "bound. arcs: ours as lines and exact arcs (OffsetUnionPieces from the polygon at "
      "max(tolerance, r / 16)), pieces per input vertex, area, the bound achieved; ok also "
      "needs its bound within the tolerance and its area between the exact lower bound and the "
      "polygon's\n");
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
