// General 2D Minkowski sums: MinkowskiSum against CGAL's minkowski_sum_2
// (reduced convolution, exact kernel) in the same run. Each side runs in its
// own child process so its peak memory is its own and CGAL can be capped.
// Correctness: the symmetric difference with CGAL's sum where CGAL finishes,
// and on every case exact membership of sampled points (CGAL do_intersect of
// a and x - b) against our polygons.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench.h"
#include "cgal_oracle.h"
#include "cspace/geometry/measure_2d.h"
#include "cspace/geometry/minkowski_sum_2d.h"
#include "cspace/geometry/predicates_2d.h"
#include "cspace/geometry/validate_2d.h"
#include "random_polygons.h"

namespace cspace::bench {
namespace {

using geometry::PolygonWithHoles;

struct ChildResult {
  bool finished = false;
  double values[5] = {0, 0, 0, 0, 0};
  long max_rss_kb = 0;
};

// Runs f in a child process; f fills up to five numbers. Kills it after cap_s.
ChildResult RunInChild(const std::function<void(double*)>& f, double cap_s) {
  int fds[2];
  ChildResult out;
  if (pipe(fds) != 0) return out;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    double v[5] = {0, 0, 0, 0, 0};
    f(v);
    if (write(fds[1], v, sizeof v) != sizeof v) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(cap_s);
  int status = 0;
  struct rusage usage {};
  while (true) {
    const pid_t r = wait4(pid, &status, WNOHANG, &usage);
    if (r == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      close(fds[0]);
      return out;
    }
    usleep(2000);
  }
  out.finished = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                 read(fds[0], out.values, sizeof out.values) == sizeof out.values;
  out.max_rss_kb = usage.ru_maxrss;
  close(fds[0]);
  return out;
}

struct Case {
  std::string name;
  PolygonWithHoles a, b;
};

std::vector<Case> Suite() {
  std::mt19937_64 rng(77);
  std::vector<Case> cases;
  cases.push_back({"convex 4096x4096", testing::RandomConvexPolygon(rng, 4096, 1.0, 1.0, {0, 0}),
                   testing::RandomConvexPolygon(rng, 4096, 2.0, 1.0, {3, 1})});
  cases.push_back({"star 200 + star 50", testing::RandomStar(rng, 200, 1.0, 0.5, {0, 0}),
                   testing::RandomStar(rng, 50, 0.3, 0.4, {0, 0})});
  cases.push_back({"star 2000 (70%) + star 200 (60%)",
                   testing::RandomStar(rng, 2000, 1.0, 0.7, {0, 0}),
                   testing::RandomStar(rng, 200, 0.3, 0.6, {0, 0})});
  cases.push_back(
      {"comb 20 + square", testing::Comb(20, 1.0, 5.0, 1.0), testing::Rectangle(0, 0, 0.3, 0.3)});
  cases.push_back({"spiral 4 turns + 32-gon", testing::Spiral(4.0, 64, 1.0),
                   testing::RegularPolygon(32, 0.4, {0, 0})});
  cases.push_back({"square 9 holes + square", testing::SquareWithHoles(3, 12.0, 2.0),
                   testing::Rectangle(0, 0, 0.5, 0.5)});
  return cases;
}

// Exact membership of sampled points against CGAL's do_intersect.
int SampleMismatches(const PolygonWithHoles& a, const PolygonWithHoles& b,
                     const geometry::PolygonSet& ours, int samples) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : ours) {
    for (const auto& v : p.outer) {
      x0 = std::min(x0, v.x);
      x1 = std::max(x1, v.x);
      y0 = std::min(y0, v.y);
      y1 = std::max(y1, v.y);
    }
  }
  const double mx = 0.05 * (x1 - x0), my = 0.05 * (y1 - y0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(x0 - mx, x1 + mx), uy(y0 - my, y1 + my);
  int bad = 0;
  for (int i = 0; i < samples; ++i) {
    const geometry::Point2 x{ux(rng), uy(rng)};
    bool inside = false, on_boundary = false;
    for (const auto& p : ours) {
      const auto lo = geometry::LocatePoint(x, p.outer);
      if (lo == geometry::PointLocation::kBoundary) on_boundary = true;
      if (lo != geometry::PointLocation::kInside) continue;
      bool in_hole = false;
      for (const auto& h : p.holes) {
        const auto lh = geometry::LocatePoint(x, h);
        on_boundary |= lh == geometry::PointLocation::kBoundary;
        in_hole |= lh == geometry::PointLocation::kInside;
      }
      inside |= !in_hole;
    }
    if (on_boundary) continue;  // measure zero; rounding decides it
    if (inside != testing::CgalInSum(a, b, x)) ++bad;
  }
  return bad;
}

// The server's thread count for large sums (server/src/route_support.cpp).
int Cores() { return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u)); }

}  // namespace

int RunMinkowski2d() {
  constexpr double kCgalCap = 120.0;
  std::printf(
      "minkowski2d: ours (MinkowskiSum) vs CGAL minkowski_sum_2 (reduced convolution, Epeck), CGAL "
      "capped at %.0f s\n",
      kCgalCap);
  std::printf(
      "ours on %d threads as the server runs it (MinkowskiOptions::threads; the ratio is "
      "one thread's)\n",
      Cores());
  std::printf("%-34s %10s %10s %10s %9s %9s %9s %8s %s\n", "case", "ours ms", "threads ms",
              "CGAL ms", "ratio", "ours MB", "CGAL MB", "segments", "agree");
  std::vector<double> ratios;
  int failures = 0;
  for (const Case& c : Suite()) {
    const auto va = geometry::ValidatePolygon(c.a), vb = geometry::ValidatePolygon(c.b);
    if (!va.ok() || !vb.ok()) {
      std::printf("%-34s invalid input: %s\n", c.name.c_str(),
                  (va.ok() ? vb.error() : va.error()).message.c_str());
      return 1;
    }
    const PolygonWithHoles& a = va.value();
    const PolygonWithHoles& b = vb.value();
    const ChildResult ours = RunInChild(
        [&](double* v) {
          geometry::MinkowskiSum2 sum, on_cores;
          geometry::MinkowskiOptions unlimited;
          unlimited.max_crossings = SIZE_MAX;
          v[0] = TimePerRun([&] { sum = geometry::MinkowskiSum(a, b, unlimited).value(); }, 0.3);
          geometry::MinkowskiOptions cores = unlimited;
          cores.threads = Cores();
          v[4] = TimePerRun([&] { on_cores = geometry::MinkowskiSum(a, b, cores).value(); }, 0.3);
          v[1] = static_cast<double>(sum.stats.convolution_segments);
          // The same region on every thread count, vertex for vertex.
          v[2] =
              SampleMismatches(a, b, sum.polygons, 300) +
              (testing::CanonicalRings(on_cores.polygons) == testing::CanonicalRings(sum.polygons)
                   ? 0
                   : 1);
          v[3] = sum.area;
        },
        600.0);
    const ChildResult cgal = RunInChild(
        [&](double* v) {
          geometry::MinkowskiOptions unlimited;
          unlimited.max_crossings = SIZE_MAX;
          const auto sum = geometry::MinkowskiSum(a, b, unlimited).value();
          const auto cmp = testing::CompareWithCgal(a, b, sum.polygons);
          v[0] = cmp.cgal_seconds;
          v[1] = cmp.symmetric_difference_area / cmp.cgal_area;
        },
        kCgalCap);
    const bool samples_ok = ours.finished && ours.values[2] == 0;
    const bool cgal_ok = !cgal.finished || cgal.values[1] <= 1e-9;
    const bool agree = samples_ok && cgal_ok;
    failures += agree ? 0 : 1;
    char cgal_ms[32], ratio[32], cgal_mb[32];
    if (cgal.finished) {
      std::snprintf(cgal_ms, sizeof cgal_ms, "%.1f", 1e3 * cgal.values[0]);
      std::snprintf(ratio, sizeof ratio, "%.0fx", cgal.values[0] / ours.values[0]);
      std::snprintf(cgal_mb, sizeof cgal_mb, "%.0f", cgal.max_rss_kb / 1024.0);
      ratios.push_back(cgal.values[0] / ours.values[0]);
    } else {
      std::snprintf(cgal_ms, sizeof cgal_ms, "> %.0f s", kCgalCap);
      std::snprintf(ratio, sizeof ratio, "> %.0fx", kCgalCap / ours.values[0]);
      std::snprintf(cgal_mb, sizeof cgal_mb, "-");
      ratios.push_back(kCgalCap / ours.values[0]);
    }
    std::printf("%-34s %10.2f %10.2f %10s %9s %9.0f %9s %8.0f %s%s\n", c.name.c_str(),
                1e3 * ours.values[0], 1e3 * ours.values[4], cgal_ms, ratio,
                ours.max_rss_kb / 1024.0, cgal_mb, ours.values[1], agree ? "yes" : "NO",
                cgal.finished ? "" : " (samples only)");
    std::fflush(stdout);
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf(
      "median ratio: %.0fx (peak MB includes the process baseline and, for ours, the sampling "
      "oracle)\n",
      ratios[ratios.size() / 2]);
  return failures == 0 ? 0 : 1;
}

}  // namespace cspace::bench
