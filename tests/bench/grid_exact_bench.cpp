// grid-exact: the exact shortest path on occupancy grids (Plan over
// GridPolygons2, Search::kExact) beside the grid searches it is meant to
// beat on length, 8-connected A* and Lazy Theta* (any-angle), raw and
// tightened, on the same start/goal pairs in the same run. Maps: Moving AI's
// den312d (Dragon Age: Origins) and seeded room maps of 256^2 and 512^2
// cells. The set-up (BlockedPolygons and ShortestPaths2d, once per map) is
// timed apart from the queries. Checks in the same run: every search agrees
// with A* on found / no_path; the exact path is exactly free of the blocked
// cells' polygons and no other path is shorter than it (which would
// disprove it); none is shorter than the straight line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench.h"
#include "cspace/planner/grid_polygons.h"
#include "cspace/planner/occupancy_grid.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/shortest_path_2d.h"

namespace cspace::bench {
namespace {

using geometry::Point2;
using planner::GridCell;
using planner::OccupancyGrid;
using planner::PlanStatus;
using planner::Search;

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Max(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// Rooms of 16 to 48 cells walled by one-cell walls with doors of 1 to 3
// cells, and a few pillars: corridors, doors and corners, as in indoor maps.
OccupancyGrid RoomMap(int side, unsigned seed) {
  std::mt19937 rng(seed);
  OccupancyGrid grid(side, side);
  std::uniform_int_distribution<int> room(16, 48), door(1, 3), coin(0, 99);
  auto wall = [&](bool vertical, int at, int from, int to) {
    const int gap = std::uniform_int_distribution<int>(from, std::max(from, to - 4))(rng);
    const int width = door(rng);
    for (int k = from; k < to; ++k) {
      if (k >= gap && k < gap + width) continue;
      if (vertical)
        grid.SetBlocked(at, k, true);
      else
        grid.SetBlocked(k, at, true);
    }
  };
  for (int x = room(rng); x < side - 8; x += room(rng)) wall(true, x, 0, side);
  for (int y = room(rng); y < side - 8; y += room(rng)) {
    // Horizontal walls in pieces between the vertical ones, each with a door.
    int from = 0;
    for (int x = 1; x <= side; ++x) {
      if (x == side ||
          (grid.Blocked(x, std::max(0, y - 1)) && grid.Blocked(x, std::min(side - 1, y + 1)))) {
        if (x - from > 4) wall(false, y, from, x);
        from = x + 1;
      }
    }
  }
  std::uniform_int_distribution<int> at(0, side - 3);
  for (int k = 0; k < side * side / 400; ++k) {
    const int x = at(rng), y = at(rng), s = 1 + coin(rng) % 2;
    for (int dy = 0; dy < s; ++dy) {
      for (int dx = 0; dx < s; ++dx) grid.SetBlocked(x + dx, y + dy, true);
    }
  }
  return grid;
}

bool ReadMap(const std::string& path, OccupancyGrid& out) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  auto parsed = planner::ParseMovingAiMap(ss.str(), std::size_t(1) << 26);
  if (!parsed.ok()) return false;
  out = std::move(parsed).value();
  return true;
}

struct Row {
  std::string name;
  int width = 0, height = 0;
  std::size_t vertices = 0;
  double setup_ms = 0;
  std::vector<double> exact_ms, astar_ms, any_ms, refined_ms;
  std::vector<double> astar_ratio, any_ratio, refined_ratio;
  int found = 0, no_path = 0, failures = 0;
};

Row RunMap(const std::string& name, const OccupancyGrid& grid, int queries, unsigned seed) {
  Row row;
  row.name = name;
  row.width = grid.width();
  row.height = grid.height();
  row.vertices = planner::BlockedPolygonVertices(grid);
  const auto t0 = std::chrono::steady_clock::now();
  const planner::ShortestPaths2d paths(planner::BlockedPolygons(grid));
  row.setup_ms = Ms(t0);
  const planner::GridPolygons2 space{grid, paths};
  const geometry::PolygonSet& polygons = paths.free_space().c_obstacles();
  std::vector<GridCell> free;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (!grid.Blocked(x, y)) free.push_back({x, y});
    }
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
  for (int q = 0; q < queries; ++q) {
    const GridCell s = free[pick(rng)], g = free[pick(rng)];
    // The plan f makes, its time added to `into`.
    auto timed = [](std::vector<double>& into, auto&& f) {
      const auto t = std::chrono::steady_clock::now();
      auto plan = f();
      into.push_back(Ms(t));
      return plan;
    };
    const planner::PathPlan exact = timed(row.exact_ms, [&] {
      return planner::Plan(space, {s, g, Search::kExact});
    });
    const planner::GridPlan astar = timed(row.astar_ms, [&] {
      return planner::Plan(grid, {s, g, Search::kAStar});
    });
    const planner::GridPlan any = timed(row.any_ms, [&] {
      return planner::Plan(grid, {s, g, Search::kAnyAngle});
    });
    const planner::PathPlan refined = timed(row.refined_ms, [&] {
      return planner::Plan(space, {s, g, Search::kAnyAngle});
    });
    const bool agree = exact.status == astar.status && any.status == astar.status &&
                       refined.status == astar.status;
    if (!agree) {
      ++row.failures;
      std::printf("  %s %d,%d -> %d,%d: exact %s, A* %s, any-angle %s, refined %s\n", name.c_str(),
                  s.x, s.y, g.x, g.y, planner::PlanStatusName(exact.status),
                  planner::PlanStatusName(astar.status), planner::PlanStatusName(any.status),
                  planner::PlanStatusName(refined.status));
      continue;
    }
    if (astar.status != PlanStatus::kFound) {
      row.no_path += astar.status == PlanStatus::kNoPath && exact.proof.has_value();
      row.failures += !exact.proof.has_value();
      continue;
    }
    ++row.found;
    bool free_path = !exact.path.empty();
    for (std::size_t k = 1; k < exact.path.size(); ++k) {
      free_path =
          free_path && !planner::SegmentHitsPolygons(exact.path[k - 1], exact.path[k], polygons);
    }
    const double straight = std::hypot(double(s.x - g.x), double(s.y - g.y));
    const double e = exact.length;
    // No other path may be shorter than the exact one (beyond its 2 eta a turn).
    const double slack = 1e-9 * std::max(1.0, e);
    const bool ok = free_path && e >= straight - 1e-9 && astar.length >= e - slack &&
                    any.length >= e - slack && refined.length >= e - slack;
    if (!ok) {
      ++row.failures;
      std::printf(
          "  %s %d,%d -> %d,%d: exact %.9f (free %d), A* %.9f, any-angle %.9f, refined %.9f\n",
          name.c_str(), s.x, s.y, g.x, g.y, e, free_path, astar.length, any.length, refined.length);
    }
    if (e > 0) {
      row.astar_ratio.push_back(astar.length / e);
      row.any_ratio.push_back(any.length / e);
      row.refined_ratio.push_back(refined.length / e);
    }
  }
  return row;
}

}  // namespace

int RunGridExact() {
  std::vector<Row> rows;
  OccupancyGrid den;
  if (!ReadMap(std::string(CSPACE_TEST_DATA_DIR) + "/maps/den312d.map", den)) {
    std::printf("grid-exact: cannot read maps/den312d.map\n");
    return 1;
  }
  rows.push_back(RunMap("den312d 65x81", den, 400, 1));
  rows.push_back(RunMap("rooms 256^2", RoomMap(256, 7), 200, 2));
  rows.push_back(RunMap("rooms 512^2", RoomMap(512, 8), 100, 3));
  if (std::getenv("CSPACE_BENCH_BIG"))
    rows.push_back(RunMap("rooms 1024^2", RoomMap(1024, 9), 20, 4));
  std::printf("%-14s %8s %9s | %9s %9s %9s %9s | %-17s %-17s %-17s | %s\n", "map", "vertices",
              "setup ms", "exact ms", "A* ms", "any ms", "refine ms", "A*/exact med max",
              "any/exact med max", "refined med max", "found/proven/failed");
  int failures = 0;
  for (const Row& r : rows) {
    std::printf(
        "%-14s %8zu %9.2f | %9.3f %9.3f %9.3f %9.3f | %7.4f %8.4f  %7.4f %8.4f  %7.4f %8.4f  | "
        "%d/%d/%d\n",
        r.name.c_str(), r.vertices, r.setup_ms, Median(r.exact_ms), Median(r.astar_ms),
        Median(r.any_ms), Median(r.refined_ms), Median(r.astar_ratio), Max(r.astar_ratio),
        Median(r.any_ratio), Max(r.any_ratio), Median(r.refined_ratio), Max(r.refined_ratio),
        r.found, r.no_path, r.failures);
    failures += r.failures;
  }
  std::printf("times: median per query on one core; ratios: path length over the exact optimum\n");
  std::printf("%-14s %9s %9s %9s %9s  (the slowest query, ms)\n", "map", "exact", "A*", "any",
              "refine");
  for (const Row& r : rows) {
    std::printf("%-14s %9.1f %9.1f %9.1f %9.1f\n", r.name.c_str(), Max(r.exact_ms), Max(r.astar_ms),
                Max(r.any_ms), Max(r.refined_ms));
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
