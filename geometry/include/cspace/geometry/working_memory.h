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
#include <string>

#include "cspace/geometry/result.h"

namespace cspace::geometry {

class MemoryGrant {
 public:
  virtual ~MemoryGrant() = default;
  // True when `bytes` more may be held until the computation ends (nothing is
  // given back before then). False refuses them; the computation then fails
  // with MemoryNotGranted. May be called from the computation's helper
  // threads (SE(2) layers), so an implementation must be thread-safe.
  virtual bool Take(std::size_t bytes) = 0;
};

// grant->Take(bytes); true without a grant (a library caller, the CLI).
inline bool TakeMemory(MemoryGrant* grant, std::size_t bytes) {
  return grant == nullptr || bytes == 0 || grant->Take(bytes);
}

// kLimitExceeded with Limit::kWorkingMemory: `bytes` were refused.
inline Error MemoryNotGranted(std::size_t bytes) {
  return Error{Status::kLimitExceeded,
               "the computation needed " + std::to_string((bytes >> 20) + 1) +
                   " MiB more working memory than could be granted",
               {},
               Limit::kWorkingMemory};
}

}  // namespace cspace::geometry
