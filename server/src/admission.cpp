#include "admission.h"

#include <algorithm>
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
  Grower me{held};
  growers_.push_back(&me);
  auto give_up = [&] {
    growers_.remove(&me);
    ++refused_;
    return false;
  };
  while (!fits()) {
    if (me.give_way) {
      ++stalls_broken_;
      return give_up();
    }
    // Every running computation waits for memory, so none will free any
    // before its wait ends. Unless one is already giving way, the one
    // holding the least (the newest of those) does: its request is refused
    // and leaves, and the others get what it held.
    const bool stalled =
        growers_.size() >= running_ &&
        std::none_of(growers_.begin(), growers_.end(), [](const Grower* g) { return g->give_way; });
    if (stalled) {
      Grower* least = growers_.front();
      for (Grower* g : growers_) {
        if (g->held <= least->held) least = g;
      }
      least->give_way = true;
      grow_cv_.notify_all();
      continue;
    }
    if (until.Expired()) return give_up();
    grow_cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  growers_.remove(&me);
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
  if (!growers_.empty()) grow_cv_.notify_all();
}

}  // namespace cspace::server
