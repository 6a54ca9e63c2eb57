#pragma once
// Admission of expensive computations: at most `slots` run at once (one per
// core by default) and at most `queue` wait for a slot; past that a request
// is refused at once (503 with Retry-After) instead of tying up a worker.
// Cheap routes (health, metrics, scene reads) never pass through here, so
// they are answered however many computations are in flight.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>

#include "cspace/geometry/deadline.h"

namespace cspace::server {

class Admission {
 public:
  Admission(int slots, int queue) : slots_(slots), queue_(queue) {}

  enum class Outcome { kAdmitted, kQueueFull, kGaveUp };

  // Takes a slot, waiting while the queue has room; kGaveUp once `until`
  // passes (or its cancel flag is set) before a slot frees. On kAdmitted the
  // caller must call Leave().
  Outcome Enter(const geometry::Deadline& until);
  void Leave();

  std::size_t running() const { return running_; }
  std::size_t waiting() const { return waiting_; }
  std::size_t refused() const { return refused_; }

 private:
  const int slots_;
  const int queue_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::atomic<std::size_t> running_{0}, waiting_{0}, refused_{0};
};

// Holds a slot for its lifetime.
class AdmissionSlot {
 public:
  explicit AdmissionSlot(Admission* a) : a_(a) {}
  ~AdmissionSlot() {
    if (a_ != nullptr) a_->Leave();
  }
  AdmissionSlot(const AdmissionSlot&) = delete;
  AdmissionSlot& operator=(const AdmissionSlot&) = delete;

 private:
  Admission* a_;
};

}  // namespace cspace::server
