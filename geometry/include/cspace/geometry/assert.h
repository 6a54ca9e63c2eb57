#pragma once
// CSPACE_ASSERT checks an internal invariant (a bug if it fails, never bad
// input: bad input is reported through Result). Enabled by the CMake option
// CSPACE_ENABLE_ASSERTS, which is on for the tested build.

#include <cstdio>
#include <cstdlib>

#if defined(CSPACE_ENABLE_ASSERTS)
#define CSPACE_ASSERT(cond)                                                                 \
  do {                                                                                      \
    if (!(cond)) {                                                                          \
      std::fprintf(stderr, "%s:%d: CSPACE_ASSERT(%s) failed\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                         \
    }                                                                                       \
  } while (false)
#else
#define CSPACE_ASSERT(cond) \
  do {                      \
  } while (false)
#endif
