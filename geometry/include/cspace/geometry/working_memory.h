#pragma once
// Working memory a computation asks its caller for as it learns it needs it.
//
// A server admits a request for the memory its body suggests, but a small body
// can need gigabytes: an offset curve at a fine tolerance has millions of
// points, an arrangement millions of crossings. Computations that are about
// to hold that much (or have just counted it) ask through this per-request
// grant, like the deadline, so that the caller can count the bytes against
// its budget and make other requests wait, or refuse them.

#include <cstddef>
#include <optional>
#include <string>

#include "cspace/geometry/deadline.h"
#include "cspace/geometry/result.h"

namespace cspace::geometry {

class MemoryGrant {
 public:
  virtual ~MemoryGrant() = default;
  // True when `bytes` more may be held until the computation ends (nothing is
  // given back before then); it may wait for them, but not past `until`.
  // False refuses them. May be called from the computation's helper threads
  // (SE(2) layers), so an implementation must be thread-safe.
  virtual bool Take(std::size_t bytes, const Deadline& until) = 0;
};

// Less than this is not asked for: a caller's estimate of a request covers
// that much besides (the server's admission adds 1 MiB to each).
inline constexpr std::size_t kUnaskedBytes = std::size_t{1} << 20;

// Asks `grant` for `bytes`, waiting no later than `deadline`: nullopt when
// they are granted (always without a grant, or below kUnaskedBytes);
// otherwise kCancelled when the deadline passed meanwhile, or kLimitExceeded
// with Limit::kWorkingMemory.
inline std::optional<Error> TakeMemory(MemoryGrant* grant, std::size_t bytes,
                                       const Deadline& deadline) {
  if (grant == nullptr || bytes < kUnaskedBytes || grant->Take(bytes, deadline)) {
    return std::nullopt;
  }
  if (deadline.Expired()) return Error{Status::kCancelled, "the deadline passed", {}};
  return Error{Status::kLimitExceeded,
               "the computation needed " + std::to_string((bytes >> 20) + 1) +
                   " MiB more working memory than could be granted",
               {},
               Limit::kWorkingMemory};
}

}  // namespace cspace::geometry
