#include "admission.h"

#include <chrono>

namespace cspace::server {

Admission::Outcome Admission::Enter(const geometry::Deadline& until, std::size_t bytes) {
  std::unique_lock lock(mu_);
  if (Fits(bytes)) {
    ++running_;
    in_use_ += bytes;
    return Outcome::kAdmitted;
  }
  if (waiting_ >= static_cast<std::size_t>(queue_)) {
    ++refused_;
    return Outcome::kQueueFull;
  }
  Waiter me;
  me.bytes = bytes;
  const auto at = waiters_.insert(waiters_.end(), &me);
  ++waiting_;
  // Wakes every 50 ms to notice the deadline or a client that has gone.
  while (!me.admitted) {
    if (until.Expired()) {
      waiters_.erase(at);
      --waiting_;
      ++refused_;
      return Outcome::kGaveUp;
    }
    me.cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return Outcome::kAdmitted;  // Leave counted it running and took it off the queue
}

bool Admission::Grow(std::size_t held, std::size_t extra, const geometry::Deadline& until) {
  std::unique_lock lock(mu_);
  auto fits = [&] { return in_use_ == held || in_use_ + extra <= memory_; };
  ++growing_;
  while (!fits()) {
    if (until.Expired()) {
      --growing_;
      ++refused_;
      return false;
    }
    grow_cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  --growing_;
  in_use_ += extra;
  return true;
}

void Admission::Leave(std::size_t bytes) {
  std::lock_guard lock(mu_);
  --running_;
  in_use_ -= bytes;
  // A freed budget may admit several small requests: the waiters that fit,
  // in the order they came. Each is woken under the lock, as its Waiter
  // lives on its stack only until it sees `admitted`.
  for (auto it = waiters_.begin();
       it != waiters_.end() && running_ < static_cast<std::size_t>(slots_);) {
    Waiter* w = *it;
    if (!Fits(w->bytes)) {
      ++it;
      continue;
    }
    ++running_;
    in_use_ += w->bytes;
    --waiting_;
    w->admitted = true;
    w->cv.notify_one();
    it = waiters_.erase(it);
  }
  if (growing_ > 0) grow_cv_.notify_all();
}

}  // namespace cspace::server
