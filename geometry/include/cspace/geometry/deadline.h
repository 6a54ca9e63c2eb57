#pragma once
// A per-call deadline, checked between phases and inside long loops.

#include <chrono>

namespace cspace::geometry {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  // No deadline.
  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at), set_(true) {}
  static Deadline In(std::chrono::milliseconds ms) { return Deadline(Clock::now() + ms); }

  bool Expired() const { return set_ && Clock::now() >= at_; }

 private:
  Clock::time_point at_{};
  bool set_ = false;
};

}  // namespace cspace::geometry
