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
  ++waiting_;
  // Wakes every 50 ms to notice the deadline or a client that has gone.
  while (!Fits(bytes)) {
    if (until.Expired()) {
      --waiting_;
      ++refused_;
      return Outcome::kGaveUp;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  --waiting_;
  ++running_;
  in_use_ += bytes;
  return Outcome::kAdmitted;
}

bool Admission::Grow(std::size_t held, std::size_t extra, const geometry::Deadline& until) {
  std::unique_lock lock(mu_);
  auto fits = [&] { return in_use_ == held || in_use_ + extra <= memory_; };
  while (!fits()) {
    if (until.Expired()) {
      ++refused_;
      return false;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  in_use_ += extra;
  return true;
}

void Admission::Leave(std::size_t bytes) {
  {
    std::lock_guard lock(mu_);
    --running_;
    in_use_ -= bytes;
  }
  cv_.notify_all();  // a freed budget may admit several small requests
}

}  // namespace cspace::server
