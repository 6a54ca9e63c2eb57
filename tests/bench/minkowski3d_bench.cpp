// Convex 3D Minkowski sums: ConvexMinkowskiSum3 (Bekker & Roerdink method 4)
// against method 1, CGAL's convex_hull_3 of all pairwise vertex sums, on the
// same polytopes in the same run, with agreement checked (same vertex count,
// same vertex set to 1e-9, same volume to 1e-9 relative).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "bench.h"
#include "cgal_oracle_3d.h"
#include "cspace/geometry/minkowski_sum_3d.h"
#include "cspace/geometry/polytope_3d.h"
#include "polytope_checks.h"
#include "random_polytopes.h"

namespace cspace::bench {

int RunMinkowski3d() {
  std::printf(
      "minkowski3d: ours (slope-diagram overlay) vs hull of pairwise sums (CGAL convex_hull_3, "
      "Epick)\n");
  std::printf("%-30s %9s %9s %10s %11s %9s %10s %12s  %s\n", "case (input points)", "output E",
              "ours ms", "hull ms", "ratio", "ns/edge", "steps/edge", "exact evals", "agree");
  struct Case {
    const char* name;
    int na, nb;
    double rb[3];
  };
  const Case cases[] = {{"sphere 100x100", 100, 100, {1, 1, 1}},
                        {"sphere 1000x1000", 1000, 1000, {1, 1, 1}},
                        {"sphere 10000x1000", 10000, 1000, {1, 1, 1}},
                        {"ellipsoid 2000x200", 2000, 200, {3, 1, 0.25}}};
  int failures = 0;
  for (const Case& k : cases) {
    std::mt19937_64 rng(3000 + k.na + k.nb);
    const auto a = geometry::ConvexHull3(testing::EllipsoidPoints(rng, k.na, 1, 1, 1, {0, 0, 0}));
    const auto b = geometry::ConvexHull3(
        testing::EllipsoidPoints(rng, k.nb, k.rb[0], k.rb[1], k.rb[2], {2, -1, 0.5}));
    if (!a.ok() || !b.ok()) return 1;
    geometry::MinkowskiSum3 ours;
    // The best of five 0.1 s means: the machine is shared, noise only adds time.
    double t_ours = INFINITY;
    for (int trial = 0; trial < 5; ++trial) {
      t_ours = std::min(
          t_ours,
          TimePerRun([&] { ours = geometry::ConvexMinkowskiSum3(a.value(), b.value()).value(); },
                     0.1));
    }
    const testing::HullOfSums hull =
        testing::CgalHullOfSums(a.value().vertices, b.value().vertices, false);
    double extent = 1.0;
    for (const auto& v : ours.polytope.vertices) {
      extent = std::max({extent, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    }
    const bool agree =
        ours.polytope.vertices.size() == hull.vertices.size() &&
        std::fabs(ours.volume - hull.volume) <= 1e-9 * hull.volume &&
        testing::CompareVertexSets(ours.polytope, hull.vertices, 1e-9 * extent, false).empty();
    failures += agree ? 0 : 1;
    const double edges = static_cast<double>(ours.stats.overlay_edges);
    char label[40];
    std::snprintf(label, sizeof label, "%s (%zu,%zu)", k.name, a.value().vertices.size(),
                  b.value().vertices.size());
    std::printf("%-30s %9.0f %9.3f %10.1f %10.0fx %9.1f %10.2f %12zu  %s\n", label, edges,
                1e3 * t_ours, 1e3 * hull.seconds, hull.seconds / t_ours, 1e9 * t_ours / edges,
                ours.stats.walk_steps / edges, ours.stats.exact_fallbacks, agree ? "yes" : "NO");
  }
  // The hulls a request's point sets need (validate in Server-Timing):
  // ConvexHull3 (exact quickhull, coplanar triangles merged) against CGAL's
  // convex_hull_3 with the same normal form, the same faces checked.
  std::printf(
      "\nhulls: ConvexHull3 (exact quickhull) vs CGAL convex_hull_3 (Epick) + the same merge\n");
  std::printf("%-30s %9s %9s %10s %11s  %s\n", "case (points)", "faces", "ours ms", "CGAL ms",
              "ratio", "agree");
  struct HullCase {
    const char* name;
    std::vector<geometry::Point3> points;
  };
  std::mt19937_64 rng(77);
  std::vector<geometry::Point3> lattice;
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 10; ++y)
      for (int z = 0; z < 10; ++z) lattice.push_back({double(x), double(y), double(z)});
  std::shuffle(lattice.begin(), lattice.end(), rng);
  const HullCase hulls[] = {
      {"sphere 100", testing::EllipsoidPoints(rng, 100, 1, 1, 1, {0, 0, 0})},
      {"sphere 1000", testing::EllipsoidPoints(rng, 1000, 1, 1, 1, {0, 0, 0})},
      {"sphere 10000", testing::EllipsoidPoints(rng, 10000, 1, 1, 1, {0, 0, 0})},
      {"lattice 10^3", lattice}};
  for (const HullCase& k : hulls) {
    geometry::Polytope3 ours, cgal;
    double t_ours = INFINITY, t_cgal = INFINITY;
    for (int trial = 0; trial < 5; ++trial) {
      t_ours = std::min(t_ours,
                        TimePerRun([&] { ours = geometry::ConvexHull3(k.points).value(); }, 0.05));
      t_cgal =
          std::min(t_cgal, TimePerRun([&] { cgal = testing::CgalConvexHull3(k.points); }, 0.05));
    }
    const bool agree = ours.faces.size() == cgal.faces.size() &&
                       ours.vertices.size() == cgal.vertices.size() &&
                       testing::CompareVertexSets(ours, cgal.vertices, 0.0, false).empty() &&
                       std::fabs(geometry::Volume(ours) - geometry::Volume(cgal)) <=
                           1e-12 * geometry::Volume(cgal);
    failures += agree ? 0 : 1;
    std::printf("%-30s %9zu %9.3f %10.3f %10.1fx  %s\n", k.name, ours.faces.size(), 1e3 * t_ours,
                1e3 * t_cgal, t_cgal / t_ours, agree ? "yes" : "NO");
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
