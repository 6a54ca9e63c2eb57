// Point queries for external planners: ClearanceIndex2d on the C-space of a
// 100-obstacle scene, against a brute-force scan of every boundary edge with
// exact point-in-polygon tests, in the same run, with answers compared.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "bench.h"
#include "clearance_oracle.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/planner/point_query_2d.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using geometry::Point2;

}  // namespace

int RunQuery() {
  std::mt19937_64 rng(100);
  std::uniform_real_distribution<double> c(0, 100);
  std::vector<geometry::PolygonWithHoles> obstacles;
  for (int i = 0; i < 100; ++i) {
    obstacles.push_back(testing::RandomStar(rng, 16, 2.5, 0.4, {c(rng), c(rng)}, 0.3));
  }
  const geometry::PolygonSet cspace =
      geometry::BuildCspace2(obstacles, testing::Rectangle(-0.5, -0.5, 0.5, 0.5), {0, 0})
          .value()
          .obstacles;
  auto t0 = std::chrono::steady_clock::now();
  const planner::ClearanceIndex2d index(cspace);
  const double t_build =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Point2> points(1'000'000);
  for (Point2& p : points) p = {c(rng), c(rng)};
  std::printf(
      "query: 100 star obstacles (+) unit square, C-space of %zu polygons, %zu edges, %zu samples; "
      "index built in %.1f ms\n",
      cspace.size(), index.Edges(), index.Samples(), 1e3 * t_build);
  std::printf("%-10s %10s %14s %14s\n", "threads", "points", "ms", "points/s");
  std::vector<char> inside;
  std::vector<double> distance;
  for (int threads : {1, 2}) {
    t0 = std::chrono::steady_clock::now();
    index.Query(points, inside, distance, threads);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%-10d %10zu %14.1f %14.0f\n", threads, points.size(), 1e3 * t, points.size() / t);
  }
  // Baseline on the first 20 000 points, answers compared.
  const std::size_t n = 20000;
  int mismatches = 0;
  t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    const testing::Clearance want = testing::BruteForceClearance(cspace, points[i]);
    if (want.inside != bool(inside[i]) ||
        std::fabs(want.distance - distance[i]) > 1e-12 * (1 + want.distance)) {
      ++mismatches;
    }
  }
  const double tb = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "brute force (every edge, exact point in polygon): %.0f points/s; %d of %zu answers differ\n",
      n / tb, mismatches, n);
  return mismatches == 0 ? 0 : 1;
}

}  // namespace cspace::bench
