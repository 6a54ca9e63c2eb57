#pragma once
// A per-call deadline, checked between phases and inside long loops. It may
// also carry a cancellation flag (set, for instance, when the client that
// asked has gone): the deadline then counts as passed as soon as the flag is.

#include <atomic>
#include <chrono>

namespace cspace::geometry {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  // No deadline.
  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at), set_(true) {}
  static Deadline In(std::chrono::milliseconds ms) { return Deadline(Clock::now() + ms); }

  // The same deadline, also passed once *cancel is true. The flag must outlive
  // every copy of the deadline.
  Deadline WithCancel(const std::atomic<bool>* cancel) const {
    Deadline d = *this;
    d.cancel_ = cancel;
    return d;
  }

  // Passed once either has: the earlier time, and this one's cancellation
  // flag, or the other's when this has none.
  Deadline Sooner(const Deadline& other) const {
    Deadline d = *this;
    if (other.set_ && (!set_ || other.at_ < at_)) {
      d.at_ = other.at_;
      d.set_ = true;
    }
    if (d.cancel_ == nullptr) d.cancel_ = other.cancel_;
    return d;
  }

  bool Expired() const {
    return (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) ||
           (set_ && Clock::now() >= at_);
  }

 private:
  Clock::time_point at_{};
  bool set_ = false;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace cspace::geometry
