// plan2d-exact: our exact shortest path (ShortestPaths2d) and our refined
// any-angle path against OMPL's RRTConnect + simplifySolution with our exact
// validity checker and motion validator (ompl/), on the same seeded scenes in
// the same run. Each side's C-space set-up is timed apart from its queries:
// ours, the C-space (shared) and the corners' structure (a scene keeps it
// cached); OMPL's, the checkers' index and the SpaceInformation. Every path
// is checked exactly free, and no other path may be shorter than the exact
// one (which would disprove it).
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "bench.h"
#include "cspace/geometry/cspace_2d.h"
#include "cspace/ompl/validity_2d.h"
#include "cspace/planner/plan.h"
#include "cspace/planner/rasterize_2d.h"
#include "cspace/planner/shortest_path_2d.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using geometry::Point2;

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double Length(const std::vector<Point2>& path) {
  double l = 0;
  for (std::size_t k = 1; k < path.size(); ++k)
    l += std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
  return l;
}

bool ExactlyFree(const std::vector<Point2>& path, const geometry::PolygonSet& c) {
  if (path.empty()) return false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (planner::SegmentHitsPolygons(path[k - 1], path[k], c)) return false;
  }
  return true;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Totals {
  std::vector<double> exact_ms, rrt_ms, any_ratio, rrt_ratio, exact_ms_100;
  int failures = 0;
};

// One scene of `count` convex obstacles in a side x side room and five queries.
void RunScene(int count, std::uint64_t seed, Totals& totals, double side = 50) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<geometry::PolygonWithHoles> obstacles;
  for (int i = 0; i < count; ++i) {
    obstacles.push_back(testing::RandomConvexPolygon(
        rng, 4 + int(rng() % 6), 0.3 + 1.2 * u(rng), 0.2 + 0.8 * u(rng),
        {1 + (side - 2) * u(rng), 1 + (side - 2) * u(rng)}));
  }
  const geometry::PolygonWithHoles robot = testing::Rectangle(-0.3, -0.2, 0.3, 0.2);
  auto t0 = std::chrono::steady_clock::now();
  auto built = geometry::BuildCspace2(obstacles, robot, {0, 0});
  if (!built.ok()) {
    std::printf("  C-space failed: %s\n", built.error().message.c_str());
    ++totals.failures;
    return;
  }
  const geometry::PolygonSet& c = built.value().obstacles;
  const double cspace_ms = 1e3 * Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const planner::ShortestPaths2d paths(c);
  const double ours_setup_ms = 1e3 * Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  auto index = std::make_shared<const ompl_adapter::Cspace2dIndex>(c);
  const auto si = ompl_adapter::MakeSpaceInformation(index, {0, 0}, {side, side});
  const double ompl_setup_ms = 1e3 * Seconds(t0);
  const int cells = static_cast<int>(side * 10);
  const planner::GridFrame frame{{0, 0}, 0.1, cells, cells};
  t0 = std::chrono::steady_clock::now();
  const planner::OccupancyGrid grid = planner::RasterizeConservative(c, frame);
  const double grid_ms = 1e3 * Seconds(t0);
  const planner::PolygonGrid2 space{c, grid, frame, &paths};

  std::vector<double> exact_ms, any_ms, rrt_ms, any_ratio, rrt_ratio;
  for (int q = 0; q < 5; ++q) {
    Point2 s, g;
    do s = {side * u(rng), side * u(rng)};
    while (!paths.free_space().Free(s));
    do g = {side * u(rng), side * u(rng)};
    while (!paths.free_space().Free(g) || std::hypot(g.x - s.x, g.y - s.y) < side / 2);
    planner::PathPlan exact;
    const double e = TimePerRun(
        [&] {
          exact = planner::Plan(space, {s, g, planner::Search::kExact});
        },
        0.05);
    if (exact.status != planner::PlanStatus::kFound) continue;  // enclosed: no path to compare
    planner::PathPlan any;
    const double a = TimePerRun(
        [&] {
          any = planner::Plan(space, {s, g, planner::Search::kAnyAngle});
        },
        0.05);
    t0 = std::chrono::steady_clock::now();
    const auto rrt =
        ompl_adapter::SolvePath(si, std::make_shared<::ompl::geometric::RRTConnect>(si), s, g, 5.0,
                                /*simplify=*/true);
    const double r = Seconds(t0);
    const double l = exact.length, la = Length(any.path), lr = Length(rrt);
    // Exactly free, and none shorter than the exact path (1e-12: rounding of the sums).
    const bool ok = ExactlyFree(exact.path, c) && ExactlyFree(any.path, c) && ExactlyFree(rrt, c) &&
                    la >= l * (1 - 1e-12) && lr >= l * (1 - 1e-12);
    if (!ok) {
      ++totals.failures;
      std::printf("  MISMATCH scene seed %llu query %d: exact %.9f any-angle %.9f rrt %.9f\n",
                  static_cast<unsigned long long>(seed), q, l, la, lr);
    }
    exact_ms.push_back(1e3 * e);
    any_ms.push_back(1e3 * a);
    rrt_ms.push_back(1e3 * r);
    any_ratio.push_back(la / l);
    rrt_ratio.push_back(lr / l);
  }
  std::printf(
      "%9d %8zu %8zu %9.2f %8.2f %8.2f %8.2f | %8.3f %8.3f %8.3f %6.2fx | %9.6f %9.6f | %7.3f\n",
      count, c.size(), paths.corners(), cspace_ms, ours_setup_ms, grid_ms, ompl_setup_ms,
      Median(exact_ms), Median(any_ms), Median(rrt_ms),
      Median(rrt_ms) / std::max(Median(exact_ms), 1e-9), Median(any_ratio),
      any_ratio.empty() ? 0.0 : *std::max_element(any_ratio.begin(), any_ratio.end()),
      Median(rrt_ratio));
  auto append = [](std::vector<double>& to, const std::vector<double>& from) {
    to.insert(to.end(), from.begin(), from.end());
  };
  append(totals.exact_ms, exact_ms);
  append(totals.rrt_ms, rrt_ms);
  append(totals.any_ratio, any_ratio);
  append(totals.rrt_ratio, rrt_ratio);
  if (count == 100) append(totals.exact_ms_100, exact_ms);
}

}  // namespace

int RunPlan2dExact() {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  ::ompl::RNG::setSeed(17);
  std::printf(
      "plan2d-exact: 50 x 50 rooms of random convex obstacles (and two larger rooms of 1500 and\n"
      "3000), robot 0.6 x 0.4, 5 queries each; convex: the C-obstacles' convex corners\n"
      "(start and goal >= 25 apart); setup in ms: the C-space (shared), our corners' structure,\n"
      "our 0.1 grid (any-angle only), OMPL's checkers' index + SpaceInformation. Queries: exact\n"
      "(cached scene) and our refined any-angle (0.1 grid) against RRTConnect + simplify (exact\n"
      "checkers), medians in ms; lengths over the exact optimum: our refined any-angle median /\n"
      "max, RRTConnect median\n"
      "%9s %8s %8s %9s %8s %8s %8s | %8s %8s %8s %7s | %9s %9s | %7s\n",
      "obstacles", "C-obst", "convex", "C-space", "corners", "grid", "OMPL", "exact", "any",
      "RRTConn", "ratio", "any med", "any max", "RRT len");
  Totals totals;
  std::uint64_t seed = 2017;
  for (int count : {10, 30, 100, 300}) {
    for (int k = 0; k < 3; ++k) RunScene(count, seed++, totals);
  }
  // Scenes of more corners than the tangent lists were once kept for (3072):
  // 1500 and 3000 obstacles in rooms of 120 and 170.
  RunScene(1500, seed++, totals, 120);
  RunScene(3000, seed++, totals, 170);
  std::printf(
      "all %zu queries: exact median %.3f ms, RRTConnect median %.3f ms (%.1fx); 100-obstacle "
      "exact median %.3f ms, max %.3f ms; refined any-angle / optimum median %.6f, max %.6f; "
      "RRTConnect / optimum median %.4f; %d mismatches\n",
      totals.exact_ms.size(), Median(totals.exact_ms), Median(totals.rrt_ms),
      Median(totals.rrt_ms) / std::max(Median(totals.exact_ms), 1e-9), Median(totals.exact_ms_100),
      totals.exact_ms_100.empty()
          ? 0.0
          : *std::max_element(totals.exact_ms_100.begin(), totals.exact_ms_100.end()),
      Median(totals.any_ratio),
      totals.any_ratio.empty()
          ? 0.0
          : *std::max_element(totals.any_ratio.begin(), totals.any_ratio.end()),
      Median(totals.rrt_ratio), totals.failures);
  return totals.failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
