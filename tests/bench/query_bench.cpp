// Point queries for external planners: ClearanceIndex2d on the C-space of a
// 100-obstacle scene, against a brute-force scan of every boundary edge with
// exact point-in-polygon tests, in the same run, with answers compared. Then
// a disk robot's C-space over its exact arcs against the same index over its
// conservative polygons, both checked against the exact offsets.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "bench.h"
#include "clearance_oracle.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/planner/point_query_2d.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using geometry::Point2;

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The same obstacles for a disk robot of radius 0.5 (tolerance 1e-4): the
// index over the C-obstacles' lines and exact arcs (CurvedObstaclesAsBuilt)
// against the index over their polygons, on the same points. Oracle: p is in
// the exact C-space iff its distance to the obstacles' union is at most r,
// and outside, its distance is that minus r. Checked on 20 000 random points
// and 20 000 at r +- 1e-7 from the obstacles' vertices (on their arcs where
// they are convex), 1e3 times finer than the tolerance: the
// arcs' index must be right on all of them where it is within its bound
// (every ring certified), never free where the exact C-space is not, and
// inside only within its bound of it.
bool RunDiskQuery(const std::vector<geometry::PolygonWithHoles>& obstacles,
                  const std::vector<Point2>& points) {
  constexpr double r = 0.5;
  std::vector<geometry::RoundedShape2> shapes;
  for (const auto& o : obstacles) shapes.push_back(geometry::MakeRoundedPolygon(o, 0));
  const auto cspace =
      geometry::BuildCurvedCspace2(shapes, geometry::MakeDisk({0, 0}, r), {0, 0}, 1e-4);
  if (!cspace.ok()) return false;
  auto t0 = std::chrono::steady_clock::now();
  const geometry::OffsetPieces pieces = geometry::CurvedObstaclesAsBuilt(cspace.value());
  const double t_pieces = Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const planner::ClearanceIndex2d arcs(pieces.polygons);
  const double t_arcs = Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const planner::ClearanceIndex2d polygons(cspace.value().obstacles);
  const double t_polygons = Seconds(t0);
  std::printf(
      "disk robot r = %.1f: %zu arcs and %zu lines (%zu rings left as polygons, bound %.2g) in "
      "%.1f ms, index %.1f ms (%zu samples); polygons' index %.1f ms (%zu samples), bound %.2g\n",
      r, pieces.arcs, pieces.lines, pieces.line_rings, pieces.bound, 1e3 * t_pieces, 1e3 * t_arcs,
      arcs.Samples(), 1e3 * t_polygons, polygons.Samples(), cspace.value().curve_bound);
  std::printf("%-10s %10s %14s %14s %8s\n", "threads", "points", "arcs ms", "polygons ms", "ratio");
  std::vector<char> inside_a, inside_p;
  std::vector<double> distance_a, distance_p;
  for (int threads : {1, 2}) {
    t0 = std::chrono::steady_clock::now();
    arcs.Query(points, inside_a, distance_a, threads);
    const double ta = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    polygons.Query(points, inside_p, distance_p, threads);
    const double tp = Seconds(t0);
    std::printf("%-10d %10zu %14.1f %14.1f %7.2fx\n", threads, points.size(), 1e3 * ta, 1e3 * tp,
                tp / ta);
  }
  // The checked points: random ones, and pairs about the exact boundary.
  const auto cores = geometry::UnionPolygons(obstacles);
  if (!cores.ok()) return false;
  std::vector<Point2> checked(points.begin(), points.begin() + 20000);
  for (std::size_t i = 0; checked.size() < 40000; ++i) {
    // About a vertex, along the middle of its normal cone: on its arc when
    // the vertex is convex (where the polygons cut the corner).
    const geometry::Ring& ring = obstacles[i % obstacles.size()].outer;
    const std::size_t n = ring.size(), k = (i / obstacles.size()) % n;
    const Point2 a = ring[(k + n - 1) % n], v = ring[k], b = ring[(k + 1) % n];
    const double la = std::hypot(v.x - a.x, v.y - a.y), lb = std::hypot(b.x - v.x, b.y - v.y);
    const double nx = (v.y - a.y) / la + (b.y - v.y) / lb,
                 ny = -(v.x - a.x) / la - (b.x - v.x) / lb;
    const double len = std::hypot(nx, ny), out = r + (i % 2 ? 1e-7 : -1e-7);
    checked.push_back({v.x + out * nx / len, v.y + out * ny / len});
  }
  arcs.Query(checked, inside_a, distance_a, 2);
  polygons.Query(checked, inside_p, distance_p, 2);
  const bool certified = pieces.line_rings == 0 && pieces.wide_rings == 0;
  int wrong_a = 0, wrong_p = 0, under_a = 0, far_a = 0;
  for (std::size_t i = 0; i < checked.size(); ++i) {
    const testing::Clearance c = testing::BruteForceClearance(cores.value(), checked[i]);
    const double core = c.inside ? 0.0 : c.distance;
    const bool in = core <= r;
    if (in && !inside_a[i]) ++under_a;
    wrong_a += bool(inside_a[i]) != in;
    // Inside where the exact C-space is not: only within the stated bound.
    if (!in && inside_a[i] && core - r > pieces.bound) ++far_a;
    wrong_p += bool(inside_p[i]) != in;
    if (!in && std::fabs(distance_a[i] - (core - r)) > pieces.bound + 1e-12) ++far_a;
  }
  std::printf(
      "checked %zu points (half at r +- 1e-7 from vertices): inside wrong: arcs %d, polygons "
      "%d; arcs free inside the exact C-space: %d; beyond the bound (an inside or a distance): "
      "%d\n",
      checked.size(), wrong_a, wrong_p, under_a, far_a);
  return under_a == 0 && far_a == 0 && (!certified || wrong_a == 0) && wrong_a < wrong_p;
}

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
  return mismatches == 0 && RunDiskQuery(obstacles, points) ? 0 : 1;
}

}  // namespace cspace::bench
