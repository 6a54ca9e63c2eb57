// RunPair: both halves run, exceptions come back to the caller once both
// are done, and with a helper free the second half runs beside the first.
#include "cspace/geometry/helper_threads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace cspace::geometry {
namespace {

TEST(RunPair, RunsBothHalvesOnce) {
  for (int round = 0; round < 200; ++round) {
    int first = 0, second = 0;
    RunPair([&] { ++first; }, [&] { ++second; });
    ASSERT_EQ(first, 1) << round;
    ASSERT_EQ(second, 1) << round;
  }
}

TEST(RunPair, TheSecondRunsBesideTheFirstWhenAHelperIsFree) {
  // first() waits for second() to have begun: that can only happen when
  // second() runs on another thread. The wait is long so that a slow
  // machine does not fail it; it ends as soon as second() begins.
  std::mutex mutex;
  std::condition_variable began;
  bool second_began = false, seen = false;
  std::thread::id first_thread, second_thread;
  RunPair(
      [&] {
        first_thread = std::this_thread::get_id();
        std::unique_lock<std::mutex> lock(mutex);
        seen = began.wait_for(lock, std::chrono::seconds(30), [&] { return second_began; });
      },
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        second_thread = std::this_thread::get_id();
        second_began = true;
        began.notify_all();
      });
  EXPECT_TRUE(seen);
  EXPECT_NE(first_thread, second_thread);
}

TEST(RunPair, AnExceptionOfEitherHalfReachesTheCallerAfterBoth) {
  std::atomic<int> finished{0};
  EXPECT_THROW(RunPair([&] { ++finished; },
                       [&] {
                         ++finished;
                         throw std::runtime_error("second");
                       }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 2);
  // The first's exception wins when both throw; the second has finished
  // (or never begun) when RunPair returns, so its frame is not used after.
  for (int round = 0; round < 50; ++round) {
    std::atomic<bool> second_running{false};
    try {
      RunPair([] { throw std::logic_error("first"); },
              [&] {
                second_running = true;
                std::this_thread::sleep_for(std::chrono::microseconds(200));
                second_running = false;
                throw std::runtime_error("second");
              });
      ADD_FAILURE() << "no exception";
    } catch (const std::logic_error& e) {
      EXPECT_STREQ(e.what(), "first");
    }
    EXPECT_FALSE(second_running.load()) << round;
  }
}

TEST(RunPair, ManyCallersAtOnceEachGetTheirOwnAnswers) {
  // More callers than helpers: those that find no free helper run both
  // halves themselves.
  std::vector<std::thread> callers;
  std::atomic<int> wrong{0};
  for (int c = 0; c < 8; ++c) {
    callers.emplace_back([c, &wrong] {
      for (int round = 0; round < 300; ++round) {
        long a = 0, b = 0;
        RunPair([&] { a = c * 1000 + round; }, [&] { b = -(c * 1000 + round); });
        if (a != c * 1000 + round || b != -a) ++wrong;
      }
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(wrong.load(), 0);
}

}  // namespace
}  // namespace cspace::geometry
