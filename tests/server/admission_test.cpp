// Admission of computations (server/src/admission.h): slots, queue and the
// working-memory budget, through its own header.
#include "admission.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace cspace::server {
namespace {

using geometry::Deadline;
using std::chrono::milliseconds;

TEST(Admission, SlotsThenQueueThenRefusal) {
  Admission a(/*slots=*/2, /*queue=*/1);
  EXPECT_EQ(a.Enter(Deadline::In(milliseconds(10))), Admission::Outcome::kAdmitted);
  EXPECT_EQ(a.Enter(Deadline::In(milliseconds(10))), Admission::Outcome::kAdmitted);
  // The third waits in the queue (and gives up at its deadline); a fourth,
  // arriving while it waits, finds the queue full.
  std::atomic<bool> waiting_done{false};
  Admission::Outcome third{};
  std::thread t([&] {
    third = a.Enter(Deadline::In(milliseconds(300)));
    waiting_done = true;
  });
  while (a.waiting() == 0) std::this_thread::yield();
  EXPECT_EQ(a.Enter(Deadline::In(milliseconds(10))), Admission::Outcome::kQueueFull);
  t.join();
  EXPECT_EQ(third, Admission::Outcome::kGaveUp);
  EXPECT_EQ(a.refused(), 2u);
  a.Leave();
  EXPECT_EQ(a.Enter(Deadline::In(milliseconds(10))), Admission::Outcome::kAdmitted);
  EXPECT_EQ(a.running(), 2u);
}

TEST(Admission, AWaiterTakesTheSlotThatFrees) {
  Admission a(1, 4);
  ASSERT_EQ(a.Enter(Deadline()), Admission::Outcome::kAdmitted);
  Admission::Outcome second{};
  std::thread t([&] { second = a.Enter(Deadline::In(milliseconds(5000))); });
  while (a.waiting() == 0) std::this_thread::yield();
  a.Leave();
  t.join();
  EXPECT_EQ(second, Admission::Outcome::kAdmitted);
  EXPECT_EQ(a.running(), 1u);
}

// Waiters take freed slots in the order they came, so under a steady load
// no request waits behind ones that came after it (a wake-them-all queue
// let a late waiter overtake and stretched the slowest answers).
TEST(Admission, WaitersAreAdmittedInTheOrderTheyCame) {
  Admission a(1, 16);
  ASSERT_EQ(a.Enter(Deadline()), Admission::Outcome::kAdmitted);
  constexpr int kWaiters = 8;
  std::mutex mu;
  std::vector<int> order;
  std::vector<std::thread> threads;
  for (int i = 0; i < kWaiters; ++i) {
    threads.emplace_back([&, i] {
      ASSERT_EQ(a.Enter(Deadline::In(milliseconds(20000))), Admission::Outcome::kAdmitted);
      {
        std::lock_guard lock(mu);
        order.push_back(i);
      }
      a.Leave();
    });
    while (a.waiting() != static_cast<std::size_t>(i + 1)) std::this_thread::yield();
  }
  a.Leave();
  for (std::thread& t : threads) t.join();
  std::vector<int> expected(kWaiters);
  for (int i = 0; i < kWaiters; ++i) expected[i] = i;
  EXPECT_EQ(order, expected);
  EXPECT_EQ(a.running(), 0u);
  EXPECT_EQ(a.waiting(), 0u);
}

TEST(Admission, CancelledWaiterGivesUp) {
  Admission a(1, 4);
  ASSERT_EQ(a.Enter(Deadline()), Admission::Outcome::kAdmitted);
  std::atomic<bool> cancel{false};
  Admission::Outcome second{};
  std::thread t([&] { second = a.Enter(Deadline().WithCancel(&cancel)); });
  while (a.waiting() == 0) std::this_thread::yield();
  cancel = true;
  t.join();
  EXPECT_EQ(second, Admission::Outcome::kGaveUp);
}

TEST(Admission, MemoryBudgetHoldsBackLargeRequests) {
  Admission a(/*slots=*/4, /*queue=*/0, /*memory_bytes=*/100);
  ASSERT_EQ(a.Enter(Deadline(), 60), Admission::Outcome::kAdmitted);
  EXPECT_EQ(a.memory_in_use(), 60u);
  // A free slot, but 60 + 50 > 100: with no queue, refused.
  EXPECT_EQ(a.Enter(Deadline(), 50), Admission::Outcome::kQueueFull);
  EXPECT_EQ(a.Enter(Deadline(), 40), Admission::Outcome::kAdmitted);
  a.Leave(60);
  a.Leave(40);
  // Larger than the whole budget: runs, alone.
  EXPECT_EQ(a.Enter(Deadline(), 1000), Admission::Outcome::kAdmitted);
  EXPECT_EQ(a.Enter(Deadline(), 1), Admission::Outcome::kQueueFull);
  a.Leave(1000);
  EXPECT_EQ(a.memory_in_use(), 0u);
}

TEST(Admission, EstimateGrowsWithTheBody) {
  EXPECT_GT(Admission::EstimateBytes(16u << 20), 30u * (16u << 20));
  EXPECT_GE(Admission::EstimateBytes(0), 1u << 20);
  // A binary body: 4 MB of CBOR empty arrays peaked at 64 bytes a byte.
  EXPECT_GE(Admission::EstimateBytes(4u << 20, true), 64u * (4u << 20));
}

// A running request may grow its memory (a planning grid): alone it always
// may; beside another it waits for that one's memory, or gives up at its
// deadline; what it grew is given back with the slot.
TEST(Admission, GrowingWaitsForTheBudget) {
  Admission a(/*slots=*/2, /*queue=*/4, /*memory_bytes=*/100);
  {
    ASSERT_EQ(a.Enter(Deadline::In(milliseconds(10)), 10), Admission::Outcome::kAdmitted);
    AdmissionSlot alone(&a, 10);  // gives the slot and its memory back
    EXPECT_TRUE(alone.Grow(500, Deadline::In(milliseconds(10))));  // alone: over the budget is fine
    EXPECT_EQ(a.memory_in_use(), 510u);
  }
  EXPECT_EQ(a.memory_in_use(), 0u);

  ASSERT_EQ(a.Enter(Deadline::In(milliseconds(10)), 60), Admission::Outcome::kAdmitted);
  {
    ASSERT_EQ(a.Enter(Deadline::In(milliseconds(10)), 10), Admission::Outcome::kAdmitted);
    AdmissionSlot second(&a, 10);
    EXPECT_FALSE(second.Grow(50, Deadline::In(milliseconds(50))));  // 60 + 10 + 50 > 100
    std::thread leave([&] {
      std::this_thread::sleep_for(milliseconds(50));
      a.Leave(60);
    });
    EXPECT_TRUE(second.Grow(50, Deadline::In(milliseconds(5000))));  // once the 60 are back
    leave.join();
    EXPECT_EQ(a.memory_in_use(), 60u);
  }
  EXPECT_EQ(a.memory_in_use(), 0u);
  EXPECT_EQ(a.running(), 0u);
}

// Two computations that each wait for memory the other holds would wait out
// their whole waits (30 s in the server) and then both be refused. The one
// that finds every running computation waiting gives way at once, and the
// other gets the memory it frees. (Without that, this test waits ten
// minutes.)
TEST(Admission, TwoGrowingComputationsDoNotWaitForEachOther) {
  Admission a(/*slots=*/2, /*queue=*/4, /*memory_bytes=*/100);
  ASSERT_EQ(a.Enter(Deadline(), 40), Admission::Outcome::kAdmitted);
  ASSERT_EQ(a.Enter(Deadline(), 40), Admission::Outcome::kAdmitted);
  std::atomic<int> granted{0}, refused{0};
  auto grow = [&] {
    if (a.Grow(40, 50, Deadline::In(std::chrono::minutes(10)))) {
      ++granted;
      a.Leave(90);
    } else {
      ++refused;
      a.Leave(40);  // as the refused request's slot does
    }
  };
  std::thread first(grow), second(grow);
  first.join();
  second.join();
  EXPECT_EQ(granted.load(), 1);
  EXPECT_EQ(refused.load(), 1);
  EXPECT_EQ(a.stalls_broken(), 1u);
  EXPECT_EQ(a.memory_in_use(), 0u);
  EXPECT_EQ(a.running(), 0u);

  // One waiting while the other computes is no stall: it waits for the
  // other's memory and gets it.
  ASSERT_EQ(a.Enter(Deadline(), 40), Admission::Outcome::kAdmitted);
  ASSERT_EQ(a.Enter(Deadline(), 40), Admission::Outcome::kAdmitted);
  std::thread waiter([&] { EXPECT_TRUE(a.Grow(40, 50, Deadline::In(std::chrono::minutes(10)))); });
  std::this_thread::sleep_for(milliseconds(100));
  a.Leave(40);
  waiter.join();
  EXPECT_EQ(a.memory_in_use(), 90u);
  a.Leave(90);
  EXPECT_EQ(a.stalls_broken(), 1u);
}

}  // namespace
}  // namespace cspace::server
