#pragma once
/// @file assert.hpp
/// USV_ASSERT(condition, message): an invariant of the code at an API boundary (sizes, indices,
/// finite inputs), as opposed to bad user input, which is an InputError (error.hpp). On in
/// Debug and sanitizer builds (USV_ASSERTIONS=1, cmake/UsvOptions.cmake): a broken invariant
/// prints the condition, the message and the place, then aborts. Compiled out elsewhere: the
/// condition is not even evaluated, so an assertion costs nothing in Release.

#include <cstdio>
#include <cstdlib>

namespace usv::detail {

[[noreturn]] inline void assertion_failed(const char* condition, const char* message,
                                          const char* file, int line) {
  std::fprintf(stderr, "%s:%d: USV_ASSERT(%s) failed: %s\n", file, line, condition, message);
  std::abort();
}

}  // namespace usv::detail

#if defined(USV_ASSERTIONS) && USV_ASSERTIONS
#define USV_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0)  \
               : ::usv::detail::assertion_failed(#condition, message, __FILE__, __LINE__))
#else
// sizeof keeps the operands "used" (no unused-variable warnings) without evaluating them
#define USV_ASSERT(condition, message) static_cast<void>(sizeof(!(condition)))
#endif
