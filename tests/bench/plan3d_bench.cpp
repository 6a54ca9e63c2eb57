// 3D voxel planning: exact voxelization of random convex C-obstacles on 128^3,
// then 26-connected A* against Dijkstra (same moves and block rule, zero
// heuristic) with lengths compared, and any-angle against A*.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "bench.h"
#include "cspace/geometry/polytope_3d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/voxel_3d.h"
#include "random_polytopes.h"

namespace cspace::bench {
namespace {

using planner::VoxelGrid;

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Independent 26-connected Dijkstra: a move needs every voxel of its block
// free, as Plan's A* on a VoxelSpace3. Returns the centre-to-centre length, -1 if none.
double Dijkstra3(const VoxelGrid& g, std::array<int, 3> s, std::array<int, 3> t) {
  const auto& f = g.frame;
  std::vector<double> dist(f.Cells(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const std::size_t si = g.Index(s[0], s[1], s[2]), ti = g.Index(t[0], t[1], t[2]);
  dist[si] = 0;
  open.push({0, si});
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist[c]) continue;
    if (c == ti) return d;
    const int i = int(c % f.nx), j = int((c / f.nx) % f.ny),
              k = int(c / (std::size_t(f.nx) * f.ny));
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          bool ok = true;
          for (int ez = std::min(0, dz); ez <= std::max(0, dz) && ok; ++ez) {
            for (int ey = std::min(0, dy); ey <= std::max(0, dy) && ok; ++ey) {
              for (int ex = std::min(0, dx); ex <= std::max(0, dx) && ok; ++ex) {
                ok = g.Inside(i + ex, j + ey, k + ez) && !g.Blocked(i + ex, j + ey, k + ez);
              }
            }
          }
          if (!ok) continue;
          const std::size_t n = g.Index(i + dx, j + dy, k + dz);
          const double nd = d + std::sqrt(double(dx * dx + dy * dy + dz * dz));
          if (nd < dist[n]) {
            dist[n] = nd;
            open.push({nd, n});
          }
        }
      }
    }
  }
  return -1;
}

}  // namespace

int RunPlan3d() {
  int failures = 0;
  std::mt19937_64 rng(128);
  std::uniform_real_distribution<double> c(4.0, 124.0), r(3.0, 12.0);
  std::vector<geometry::ConvexObstacle3> obstacles;
  for (int i = 0; i < 400; ++i) {
    const auto hull = geometry::ConvexHull3(
        testing::EllipsoidPoints(rng, 16, r(rng), r(rng), r(rng), {c(rng), c(rng), c(rng)}));
    obstacles.emplace_back(hull.value());
  }
  const planner::VoxelFrame f{{0, 0, 0}, 1.0, 128, 128, 128};
  auto t0 = std::chrono::steady_clock::now();
  const VoxelGrid grid = planner::VoxelizeConservative(obstacles, f, {}).value();
  const double tv = Since(t0);
  std::size_t blocked = 0;
  for (auto b : grid.blocked) blocked += b;
  std::printf(
      "plan 3D: 128^3 voxels, 400 random convex C-obstacles, exact voxelization %.0f ms (%.1f%% "
      "blocked)\n",
      1e3 * tv, 100.0 * blocked / grid.blocked.size());
  std::printf("%-8s %10s %10s %12s %12s %8s %10s %10s\n", "query", "A* len", "A* ms", "A* exp/s",
              "Dijkstra ms", "agree", "any len", "any ms");
  std::uniform_int_distribution<int> v(0, 127);
  // One untimed search first: the first touch of the per-voxel arrays (27 MB)
  // costs page faults that later searches do not pay.
  planner::Plan(planner::VoxelSpace3{obstacles, grid},
                {f.Center(0, 0, 0), f.Center(1, 1, 1), planner::Search::kAStar});
  for (int q = 0; q < 4; ++q) {
    std::array<int, 3> s{}, t{};
    do s = {v(rng), v(rng), v(rng)};
    while (grid.Blocked(s[0], s[1], s[2]));
    do t = {v(rng), v(rng), v(rng)};
    while (grid.Blocked(t[0], t[1], t[2]) || t == s);
    const geometry::Point3 ps = f.Center(s[0], s[1], s[2]), pt = f.Center(t[0], t[1], t[2]);
    t0 = std::chrono::steady_clock::now();
    const planner::PathPlan3 a =
        planner::Plan(planner::VoxelSpace3{obstacles, grid}, {ps, pt, planner::Search::kAStar});
    const double ta = Since(t0);
    t0 = std::chrono::steady_clock::now();
    const double d = Dijkstra3(grid, s, t);
    const double td = Since(t0);
    t0 = std::chrono::steady_clock::now();
    const planner::PathPlan3 any =
        planner::Plan(planner::VoxelSpace3{obstacles, grid}, {ps, pt, planner::Search::kAnyAngle});
    const double tn = Since(t0);
    const bool found = a.status == planner::PlanStatus::kFound;
    const bool agree = found ? std::fabs(a.length - d) < 1e-9 &&
                                   any.status == planner::PlanStatus::kFound &&
                                   any.length <= a.length + 1e-9
                             : d < 0;
    failures += agree ? 0 : 1;
    std::printf("%-8d %10.3f %10.1f %12.0f %12.1f %8s %10.3f %10.1f\n", q, a.length, 1e3 * ta,
                a.expanded / ta, 1e3 * td, agree ? "yes" : "NO", any.length, 1e3 * tn);
  }
  return failures;
}

}  // namespace cspace::bench
