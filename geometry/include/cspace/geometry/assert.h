#pragma once
// CSPACE_ASSERT checks an internal invariant: a failure is a bug, never bad
// input (bad input is reported through Result). It throws
// InvariantViolation rather than aborting, so a server answers 500 for the
// one request and stays up, and a test fails with the file and line.
// Enabled by the CMake option CSPACE_ENABLE_ASSERTS (on by default).

#include <stdexcept>
#include <string>

namespace cspace::geometry {

class InvariantViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace cspace::geometry

#if defined(CSPACE_ENABLE_ASSERTS)
#define CSPACE_ASSERT(cond)                                                                \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      throw ::cspace::geometry::InvariantViolation(std::string(__FILE__) + ":" +           \
                                                   std::to_string(__LINE__) + ": " #cond); \
    }                                                                                      \
  } while (false)
#else
#define CSPACE_ASSERT(cond) \
  do {                      \
  } while (false)
#endif
