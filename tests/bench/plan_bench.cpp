// Grid planning: A* against Dijkstra (same moves, zero heuristic) on a random
// 20%-blocked 1024 x 1024 grid, and disk dilation by the exact distance
// transform against the naive cells x footprint loop, in the same run, with
// results compared.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "bench.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/planner/grid_astar.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using planner::GridCell;
using planner::OccupancyGrid;

OccupancyGrid RandomGrid(int w, int h, double density, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution blocked(density);
  OccupancyGrid g(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g.SetBlocked(x, y, blocked(rng));
  }
  return g;
}

// Baseline: Dijkstra with the same move rules; returns the length and counts expansions.
double Dijkstra(const OccupancyGrid& g, GridCell s, GridCell t, size_t* expanded) {
  const int w = g.width();
  std::vector<double> dist(size_t(w) * g.height(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const uint32_t start = static_cast<uint32_t>(g.Index(s.x, s.y)),
                 goal = static_cast<uint32_t>(g.Index(t.x, t.y));
  dist[start] = 0;
  open.push({0, start});
  *expanded = 0;
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist[c]) continue;
    ++*expanded;
    if (c == goal) return d;
    const int x = c % w, y = c / w;
    for (int k = 0; k < 8; ++k) {
      if (!planner::LegalMove(g, x, y, k)) continue;
      const int nx = x + planner::kMoveDx[k], ny = y + planner::kMoveDy[k];
      const uint32_t n = static_cast<uint32_t>(g.Index(nx, ny));
      const double nd = d + (k >= 4 ? planner::kSqrt2 : 1.0);
      if (nd < dist[n]) {
        dist[n] = nd;
        open.push({nd, n});
      }
    }
  }
  return -1;
}

OccupancyGrid NaiveDisk(const OccupancyGrid& g, double r) {
  std::vector<std::pair<int, int>> disk;
  const int k = static_cast<int>(std::ceil(r));
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      if (dx * dx + dy * dy <= r * r) disk.push_back({dx, dy});
    }
  }
  OccupancyGrid out(g.width(), g.height());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      bool hit = false;
      for (size_t i = 0; i < disk.size() && !hit; ++i) {
        const int nx = x + disk[i].first, ny = y + disk[i].second;
        hit = !g.Inside(nx, ny) || g.Blocked(nx, ny);  // off the map counts as blocked
      }
      out.SetBlocked(x, y, hit);
    }
  }
  return out;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int RunPlan() {
  int failures = 0;
  std::printf(
      "plan: 2D grid A* vs Dijkstra (8-connected, no corner cutting), 1024x1024, 20%% blocked\n");
  std::printf("%-10s %10s %12s %12s %14s %8s\n", "query", "length", "A* ms", "Dijkstra ms",
              "A* exp/s", "agree");
  const OccupancyGrid grid = RandomGrid(1024, 1024, 0.2, 7);
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> coord(0, 1023);
  for (int q = 0; q < 5; ++q) {
    GridCell s{coord(rng), coord(rng)}, t{coord(rng), coord(rng)};
    while (grid.Blocked(s.x, s.y)) s = {coord(rng), coord(rng)};
    while (grid.Blocked(t.x, t.y)) t = {coord(rng), coord(rng)};
    auto t0 = std::chrono::steady_clock::now();
    const planner::GridPlan plan = planner::Plan(grid, {s, t, planner::Search::kAStar});
    const double ta = Seconds(t0);
    size_t dexp = 0;
    t0 = std::chrono::steady_clock::now();
    const double dl = Dijkstra(grid, s, t, &dexp);
    const double td = Seconds(t0);
    const bool agree =
        plan.status == planner::PlanStatus::kFound ? std::fabs(plan.length - dl) < 1e-9 : dl < 0;
    failures += agree ? 0 : 1;
    std::printf("%-10d %10.3f %12.2f %12.2f %14.0f %8s\n", q, plan.length, 1e3 * ta, 1e3 * td,
                plan.expanded / ta, agree ? "yes" : "NO");
  }
  std::printf(
      "polygon scene, 512x512 grid over 40 random boxes (C-obstacles): A* vs any-angle (Lazy "
      "Theta*)\n");
  std::printf("%-8s %10s %10s %10s %10s %8s\n", "query", "A* len", "A* ms", "any len", "any ms",
              "free");
  geometry::PolygonSet boxes;
  std::mt19937_64 prng(10);
  std::uniform_real_distribution<double> ux(0, 100), us(1, 6);
  for (int i = 0; i < 40; ++i) {
    const double x = ux(prng), y = ux(prng);
    boxes.push_back(testing::Rectangle(x, y, x + us(prng), y + us(prng)));
  }
  auto merged = geometry::UnionPolygons(boxes);
  const geometry::PolygonSet c_obstacles = merged.ok() ? merged.value() : geometry::PolygonSet{};
  const planner::GridFrame frame{{0, 0}, 100.0 / 512, 512, 512};
  const OccupancyGrid scene = planner::RasterizeConservative(c_obstacles, frame);
  for (int q = 0; q < 4; ++q) {
    geometry::Point2 s{ux(prng), ux(prng)}, t{ux(prng), ux(prng)};
    auto t0 = std::chrono::steady_clock::now();
    const planner::PathPlan a = planner::Plan(planner::PolygonGrid2{c_obstacles, scene, frame},
                                              {s, t, planner::Search::kAStar});
    const double ta = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const planner::PathPlan b = planner::Plan(planner::PolygonGrid2{c_obstacles, scene, frame},
                                              {s, t, planner::Search::kAnyAngle});
    const double tb = Seconds(t0);
    bool free = a.status == b.status;
    for (size_t k = 1; k < b.path.size(); ++k)
      free &= !planner::SegmentHitsPolygons(b.path[k - 1], b.path[k], c_obstacles);
    free &= b.status != planner::PlanStatus::kFound || b.length <= a.length + 1e-9;
    failures += free ? 0 : 1;
    std::printf("%-8d %10.3f %10.2f %10.3f %10.2f %8s  (%s)\n", q, a.length, 1e3 * ta, b.length,
                1e3 * tb, free ? "yes" : "NO", planner::PlanStatusName(b.status));
  }
  std::printf("dilation by a disk: exact distance transform vs naive cells x footprint\n");
  std::printf("%-14s %8s %12s %12s %10s %8s\n", "grid", "radius", "EDT ms", "naive ms", "ratio",
              "agree");
  for (int size : {1024, 4096}) {
    const OccupancyGrid g = RandomGrid(size, size, 0.002, 9);
    auto t0 = std::chrono::steady_clock::now();
    const OccupancyGrid fast = planner::DilateByDisk(g, 20.0);
    const double tf = Seconds(t0);
    if (size == 1024) {
      t0 = std::chrono::steady_clock::now();
      const OccupancyGrid slow = NaiveDisk(g, 20.0);
      const double ts = Seconds(t0);
      const bool agree = fast == slow;
      failures += agree ? 0 : 1;
      std::printf("%-14s %8.0f %12.2f %12.2f %9.0fx %8s\n", "1024x1024", 20.0, 1e3 * tf, 1e3 * ts,
                  ts / tf, agree ? "yes" : "NO");
    } else {
      // The naive loop would take minutes here; check a 256 x 256 window
      // against it instead (cells inside the window's 21-cell margin see the
      // same obstacles as in the full grid, and no map edge).
      OccupancyGrid window(256 + 42, 256 + 42);
      for (int y = 0; y < window.height(); ++y) {
        for (int x = 0; x < window.width(); ++x)
          window.SetBlocked(x, y, g.Blocked(2000 + x, 2000 + y));
      }
      const OccupancyGrid slow = NaiveDisk(window, 20.0);
      bool agree = true;
      for (int y = 21; y < 21 + 256; ++y) {
        for (int x = 21; x < 21 + 256; ++x)
          agree &= slow.Blocked(x, y) == fast.Blocked(2000 + x, 2000 + y);
      }
      failures += agree ? 0 : 1;
      std::printf("%-14s %8.0f %12.2f %12s %10s %8s\n", "4096x4096", 20.0, 1e3 * tf, "(window)",
                  "-", agree ? "yes" : "NO");
    }
  }
  failures += RunPlan3d();
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
