// Convex 2D Minkowski sums: ConvexMinkowskiSum against CGAL::minkowski_sum_2
// (exact kernel) on the same inputs, with agreement checked.
#include <cmath>
#include <cstdio>
#include <random>

#include "bench.h"
#include "cgal_oracle.h"
#include "cspace/geometry/convex_sum_2d.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::bench {

int RunMinkowski2dConvex() {
  std::printf("minkowski2d-convex: ours (ConvexMinkowskiSum) vs CGAL minkowski_sum_2, Epeck\n");
  std::printf("%-12s %12s %12s %10s  %s\n", "n x m", "ours ms", "CGAL ms", "ratio", "agree");
  int failures = 0;
  for (int n : {64, 1024, 4096}) {
    std::mt19937_64 rng(4242 + n);
    // Points on a circle: the hull keeps (nearly) all of them.
    const auto a =
        geometry::ValidatePolygon(testing::RandomConvexPolygon(rng, n, 1.0, 1.0, {0, 0}));
    const auto b =
        geometry::ValidatePolygon(testing::RandomConvexPolygon(rng, n, 2.0, 1.0, {3, 1}));
    if (!a.ok() || !b.ok()) return 1;
    geometry::PolygonWithHoles ours;
    const double t_ours =
        TimePerRun([&] { ours = geometry::ConvexMinkowskiSum(a.value(), b.value()).value(); }, 0.3);
    double t_cgal = 0.0;
    const testing::OracleSum cgal = testing::CgalMinkowskiSum(a.value(), b.value(), &t_cgal);
    const bool agree = ours.outer.size() == cgal.outer_vertices &&
                       std::fabs(geometry::Area(ours) - cgal.area) <= 1e-12 * cgal.area;
    failures += agree ? 0 : 1;
    char label[32];
    std::snprintf(label, sizeof label, "%zux%zu", a.value().outer.size(), b.value().outer.size());
    std::printf("%-12s %12.4f %12.2f %9.0fx  %s\n", label, 1e3 * t_ours, 1e3 * t_cgal,
                t_cgal / t_ours, agree ? "yes" : "NO");
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
