#pragma once
// Two independent pieces of work on two cores without starting a thread:
// RunPair hands the second to one of a few helper threads that wait for
// work, started once per process. A thread started per call (std::async)
// was often placed on the caller's own core by the scheduler and began only
// when the caller finished (measured in the server: 0.3 to 0.85 ms late for
// two 0.75 ms hulls), so the pair took as long as both in turn.

#include <functional>

namespace cspace::geometry {

// Runs first() on this thread and second() on an idle helper thread; when
// no helper is idle, or none has begun second() by the time first() is
// done, second() runs here after first(). So the pair takes at most as long
// as both in turn, plus a wake-up. Returns when both have finished. An
// exception of either is rethrown here once neither runs any more (first's
// when both throw; when first throws, a second() no helper has begun is not
// run). Helpers: hardware threads minus one, 1 to 15,
// started on the first call. Nesting cannot deadlock: a caller waits
// only for work a helper has begun.
void RunPair(const std::function<void()>& first, const std::function<void()>& second);

}  // namespace cspace::geometry
