#include "admission.h"

#include <chrono>

namespace cspace::server {

Admission::Outcome Admission::Enter(const geometry::Deadline& until) {
  std::unique_lock lock(mu_);
  if (running_ < static_cast<std::size_t>(slots_)) {
    ++running_;
    return Outcome::kAdmitted;
  }
  if (waiting_ >= static_cast<std::size_t>(queue_)) {
    ++refused_;
    return Outcome::kQueueFull;
  }
  ++waiting_;
  // Wakes every 50 ms to notice the deadline or a client that has gone.
  while (running_ >= static_cast<std::size_t>(slots_)) {
    if (until.Expired()) {
      --waiting_;
      ++refused_;
      return Outcome::kGaveUp;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  --waiting_;
  ++running_;
  return Outcome::kAdmitted;
}

void Admission::Leave() {
  {
    std::lock_guard lock(mu_);
    --running_;
  }
  cv_.notify_one();
}

}  // namespace cspace::server
