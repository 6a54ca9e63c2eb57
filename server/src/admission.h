#pragma once
// Admission of expensive computations: at most `slots` run at once (one per
// core by default), together holding at most `memory_bytes` of estimated
// working memory, and at most `queue` wait; past that a request is refused at
// once (503 with Retry-After) instead of tying up a worker or the heap.
// Cheap routes (health, metrics, scene reads) never pass through here, so
// they are answered however many computations are in flight.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/working_memory.h"

namespace cspace::server {

class Admission {
 public:
  Admission(int slots, int queue, std::size_t memory_bytes = SIZE_MAX)
      : slots_(slots), queue_(queue), memory_(memory_bytes) {}

  // The working memory a request with a body of n bytes is admitted for. Point
  // lists are parsed packed (json_document.h: 8 bytes a coordinate, about
  // the size of their text), but the rest of the document tree still costs up
  // to ~30 bytes per body byte (a face index of 2 characters becomes a
  // 16-byte value in a vector), plus the geometry.
  // A CBOR or MessagePack body is denser: an empty array is one byte
  // against a 16-byte value and its vector (measured: 4 MB of them peak at
  // 256 MB, 64x), so it counts 80 bytes a byte.
  static std::size_t EstimateBytes(std::size_t body_bytes, bool binary = false) {
    return (binary ? 80 : 32) * body_bytes + (1u << 20);
  }
  // Raw float64 points (a scene's point query) are copied once into points,
  // and answered with a bit and a double each: 4 bytes a body byte covers
  // the body, the points, the answer and the query's own vectors.
  static std::size_t EstimateRawBytes(std::size_t body_bytes) {
    return 4 * body_bytes + (1u << 20);
  }

  enum class Outcome { kAdmitted, kQueueFull, kGaveUp };

  // Takes a slot and `bytes` of the memory budget, waiting while the queue
  // has room; kGaveUp once `until` passes (or its cancel flag is set) first.
  // A request larger than the whole budget runs alone. On kAdmitted the
  // caller must call Leave(bytes).
  Outcome Enter(const geometry::Deadline& until, std::size_t bytes = 0);
  void Leave(std::size_t bytes = 0);

  // For a running request that holds `held` bytes and learns it needs `extra`
  // more (a planning grid, known once its bounds are read): takes them,
  // waiting until they fit or `until` passes (false). A request holding all
  // the memory in use may always grow, as a request larger than the budget
  // runs alone. When every running computation is waiting to grow, none
  // can free memory for the others: the one holding the least is refused at
  // once (counted in stalls_broken) instead of all waiting until `until`.
  bool Grow(std::size_t held, std::size_t extra, const geometry::Deadline& until);

  std::size_t running() const { return running_; }
  std::size_t waiting() const { return waiting_; }
  std::size_t refused() const { return refused_; }
  std::size_t stalls_broken() const { return stalls_broken_; }
  std::size_t memory_in_use() const { return in_use_; }

 private:
  bool Fits(std::size_t bytes) const {
    return running_ < static_cast<std::size_t>(slots_) &&
           (in_use_ == 0 || in_use_ + bytes <= memory_);
  }

  // A request waiting for a slot, on its own thread's stack. Leave hands
  // what it frees to the waiters that fit, in the order they came, and wakes
  // only those.
  struct Waiter {
    std::size_t bytes = 0;
    bool admitted = false;
    std::condition_variable cv;
  };

  const int slots_;
  const int queue_;
  const std::size_t memory_;
  std::atomic<std::size_t> in_use_{0};
  std::mutex mu_;
  std::list<Waiter*> waiters_;  // in the order they came
  // A computation waiting in Grow, on its own thread's stack; give_way is
  // set when it is to be refused to end a stall.
  struct Grower {
    std::size_t held = 0;
    bool give_way = false;
  };
  std::condition_variable grow_cv_;
  std::list<Grower*> growers_;  // in the order they came
  std::atomic<std::size_t> running_{0}, waiting_{0}, refused_{0}, stalls_broken_{0};
};

// Holds a slot for its lifetime. As the geometry's memory grant, it grows
// the slot by what a computation asks for, waiting at most `wait` each time,
// and not past the computation's deadline or the request's cancellation.
class AdmissionSlot final : public geometry::MemoryGrant {
 public:
  AdmissionSlot(Admission* a, std::size_t bytes, std::chrono::milliseconds wait = {},
                const std::atomic<bool>* cancel = nullptr)
      : a_(a), bytes_(bytes), wait_(wait), cancel_(cancel) {}
  ~AdmissionSlot() override {
    if (a_ != nullptr) a_->Leave(bytes_);
  }
  AdmissionSlot(const AdmissionSlot&) = delete;
  AdmissionSlot& operator=(const AdmissionSlot&) = delete;

  // Admission::Grow for this slot; true at once without admission (the CLI).
  // Thread-safe: the grows of one request's threads are taken one at a time.
  bool Grow(std::size_t extra, const geometry::Deadline& until) {
    if (a_ == nullptr) return true;
    std::lock_guard lock(mu_);
    if (!a_->Grow(bytes_, extra, until)) return false;
    bytes_ += extra;
    return true;
  }

  bool Take(std::size_t bytes, const geometry::Deadline& until) override {
    return Grow(bytes, geometry::Deadline::In(wait_).WithCancel(cancel_).Sooner(until));
  }

 private:
  Admission* a_;
  std::mutex mu_;
  std::size_t bytes_;  // under mu_ while the slot is shared
  const std::chrono::milliseconds wait_;
  const std::atomic<bool>* cancel_;
};

}  // namespace cspace::server
