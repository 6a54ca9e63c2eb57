#pragma once
// Shared helpers of cspace-bench.

#include <chrono>
#include <functional>

namespace cspace::bench {

// Runs f repeatedly until at least min_seconds have passed (at least once);
// returns the mean seconds per run.
inline double TimePerRun(const std::function<void()>& f, double min_seconds) {
  int runs = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  do {
    f();
    ++runs;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed < min_seconds);
  return elapsed / runs;
}

// Each returns the process exit code: 0 when every case agreed with the baseline.
int RunMinkowski2dConvex();
int RunMinkowski2d();
int RunPlan();
int RunPlan3d();  // part of RunPlan's table
int RunMinkowski3d();
int RunQuery();
int RunPlan2dExact();  // with the OMPL adapter only
int RunSe2();          // with the OMPL adapter only: SE(2) against RRTConnect
int RunE2e();          // the real server on loopback
int RunCurved();       // polygon (+) disk against Clipper and CGAL
int RunCurveMethods();  // the seed's Figs. 29-31: the eight convolution approximations
int RunGrid();         // C-space grids: word-parallel dilation against Fig. 7's loop
int RunGridExact();    // exact shortest paths on occupancy grids against A* and Theta*

}  // namespace cspace::bench
