#include "cspace/geometry/helper_threads.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace cspace::geometry {
namespace {

struct Job {
  const std::function<void()>* work;
  std::exception_ptr error;
  bool done = false;
};

// The helpers wait on one list of posted jobs. A job is posted only while
// more helpers wait than jobs do, so a posted job is begun at once (after a
// wake-up), never queued behind other work.
class Helpers {
 public:
  // Never destroyed: the helpers are detached and may still wait at exit.
  static Helpers& Get() {
    static Helpers* const helpers = new Helpers();
    return *helpers;
  }

  // Whether job was posted (false: no helper is free for it).
  bool Post(Job* job) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (waiting_ <= pending_.size()) return false;
    pending_.push_back(job);
    work_.notify_one();
    return true;
  }

  // Whether job was taken back before a helper began it.
  bool Withdraw(Job* job) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = std::find(pending_.begin(), pending_.end(), job);
    if (it == pending_.end()) return false;
    pending_.erase(it);
    return true;
  }

  // Until a helper has finished job (which it has begun).
  void Await(const Job* job) {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [job] { return job->done; });
  }

 private:
  Helpers() {
    // One per spare hardware thread, at most 15: a pair needs one helper, so
    // more than the callers that can run at once would only wait.
    const unsigned count = std::clamp(std::thread::hardware_concurrency(), 2u, 16u) - 1;
    for (unsigned k = 0; k < count; ++k) std::thread([this] { Serve(); }).detach();
    // Until all wait, so that the first pair finds them free.
    std::unique_lock<std::mutex> lock(mutex_);
    started_.wait(lock, [this, count] { return waiting_ == count; });
  }

  void Serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ++waiting_;
      started_.notify_all();
      work_.wait(lock, [this] { return !pending_.empty(); });
      --waiting_;
      Job* job = pending_.front();
      pending_.pop_front();
      lock.unlock();
      try {
        (*job->work)();
      } catch (...) {
        job->error = std::current_exception();
      }
      lock.lock();
      job->done = true;  // the caller may return once it sees this: job is not touched after
      finished_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable work_, finished_, started_;
  std::deque<Job*> pending_;
  std::size_t waiting_ = 0;
};

}  // namespace

void RunPair(const std::function<void()>& first, const std::function<void()>& second) {
  Helpers& helpers = Helpers::Get();
  Job job{&second, nullptr, false};
  if (!helpers.Post(&job)) {
    first();
    second();
    return;
  }
  // second() refers to the caller's frame: it must not be left running
  // when first() throws.
  std::exception_ptr first_error;
  try {
    first();
  } catch (...) {
    first_error = std::current_exception();
  }
  if (helpers.Withdraw(&job)) {
    if (!first_error) second();
  } else {
    helpers.Await(&job);
  }
  if (first_error) std::rethrow_exception(first_error);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace cspace::geometry
