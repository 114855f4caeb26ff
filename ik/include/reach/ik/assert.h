// Programmer-error checks. Kept on in every build type except when
// REACH_DISABLE_ASSERTS is defined: a broken invariant stops the program with
// the file, line and message instead of producing a wrong pose.
#pragma once

#include <cstdio>
#include <cstdlib>

#if defined(REACH_DISABLE_ASSERTS)
#define REACH_ASSERT(cond, message) ((void)0)
#else
#define REACH_ASSERT(cond, message)                                                \
  do {                                                                             \
    if (!(cond)) {                                                                 \
      std::fprintf(stderr, "%s:%d: REACH_ASSERT(%s) failed: %s\n", __FILE__,      \
                   __LINE__, #cond, message);                                      \
      std::abort();                                                                \
    }                                                                              \
  } while (false)
#endif
