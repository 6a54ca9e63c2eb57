#pragma once
// Splits [0, n) into up to `threads` contiguous ranges run on their
// own threads (the caller's thread alone when one range is enough), at least
// min_per_thread items per thread. fn(begin, end) must not throw. Used by the
// grid passes of geometry and planner. Two ranges go to RunPair (the caller
// and a waiting helper thread) rather than to a thread started per call.

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

#include "cspace/geometry/helper_threads.h"

namespace cspace::geometry {

template <class Fn>
void ParallelRanges(std::size_t n, int threads, std::size_t min_per_thread, Fn&& fn) {
  threads = std::max(1, std::min<int>(threads, static_cast<int>(n / min_per_thread) + 1));
  if (threads == 1) {
    fn(std::size_t{0}, n);
    return;
  }
  if (threads == 2) {
    const std::size_t half = (n + 1) / 2;
    RunPair([&fn, half] { fn(std::size_t{0}, half); }, [&fn, half, n] { fn(half, n); });
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const std::size_t b = t * chunk, e = std::min(n, b + chunk);
    if (b >= e) break;
    pool.emplace_back([&fn, b, e] { fn(b, e); });
  }
  for (auto& th : pool) th.join();
}

}  // namespace cspace::geometry
