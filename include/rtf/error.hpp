// rtf/error.hpp: the exception rtf throws on bad input, the one place it is thrown from, the
// handler that replaces the throw when exceptions are disabled, and the debug-only assertion.
#pragma once

#include <atomic>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "rtf/detail/attributes.hpp"

/// RTF_EXCEPTIONS: 1 when the translation unit is compiled with exceptions (the default), 0
/// under -fno-exceptions (g++, clang++) or /EHs- (MSVC). Define it yourself to override.
#ifndef RTF_EXCEPTIONS
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
#define RTF_EXCEPTIONS 1
#else
#define RTF_EXCEPTIONS 0
#endif
#endif

namespace rtf {

/// Thrown by every checked factory (`from_matrix`, `rot`, ...) when its input is not
/// what the function documents: a non-orthonormal matrix, a reflection, NaN or Inf, a
/// zero axis. The message names the function, the defect and its size. Every checked
/// factory has a `try_` twin returning std::optional instead.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Thrown by a FrameTree lookup at a stamp that an edge on the path cannot give: the edge
/// holds no transform yet, or the stamp is outside its history. The message names the edge,
/// the stamp and the history's range. An InvalidArgument, so that one catch takes every
/// error of rtf; each lookup has a try_ twin returning std::optional instead.
class LookupError : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

/// What a failed check calls when exceptions are disabled: it receives the message the
/// exception would have carried. It must not return (abort, exit, longjmp out of rtf's code);
/// if it does, rtf aborts. With exceptions enabled rtf throws InvalidArgument instead and
/// never calls it.
using ErrorHandler = void (*)(const char* message);

/// The handler installed until set_error_handler replaces it: prints "rtf: <message>" on
/// stderr and aborts.
inline void print_and_abort(const char* message) noexcept {
  std::fputs("rtf: ", stderr);
  std::fputs(message, stderr);
  std::fputc('\n', stderr);
  std::abort();
}

namespace detail {
inline std::atomic<ErrorHandler>& error_handler_slot() noexcept {
  static std::atomic<ErrorHandler> slot{&print_and_abort};
  return slot;
}
}  // namespace detail

/// Installs `handler` (nullptr restores print_and_abort) for every thread and returns the
/// one it replaces. Only consulted when exceptions are disabled (RTF_EXCEPTIONS == 0).
inline ErrorHandler set_error_handler(ErrorHandler handler) noexcept {
  return detail::error_handler_slot().exchange(handler != nullptr ? handler : &print_and_abort);
}

/// The handler in force.
inline ErrorHandler error_handler() noexcept { return detail::error_handler_slot().load(); }

namespace detail {

/// Every failed check of rtf ends here: it throws Exception (rtf::InvalidArgument, or
/// rtf::LookupError for a FrameTree lookup) with `message`, or, with exceptions disabled, calls
/// the error handler (and aborts if the handler returns).
template <class Exception = InvalidArgument>
[[noreturn]] RTF_COLD void fail(const std::string& message) {
#if RTF_EXCEPTIONS
  throw Exception(message);
#else
  error_handler()(message.c_str());
  std::abort();
#endif
}

/// `function`: `why`, thrown.
[[noreturn]] RTF_COLD inline void fail(const char* function, const char* why) {
  fail(std::string(function) + ": " + why);
}

/// What a checked factory computes, written once for its throwing and its try_ spelling:
/// the value when the input is valid, else the function and the sentence saying why not.
/// Plain pointers to static text, so that a verdict costs its callers nothing to destroy
/// (the checks whose message carries numbers, from_matrix's, build it only when they throw).
template <class T>
struct Verdict {
  std::optional<T> value;
  const char* function = nullptr;
  const char* why = nullptr;
};

/// A valid verdict.
template <class T>
Verdict<T> valid(T value) {
  return {std::optional<T>(std::move(value)), nullptr, nullptr};
}
/// An invalid verdict: `function`: `why`.
template <class T>
Verdict<T> invalid(const char* function, const char* why) {
  return {std::nullopt, function, why};
}

/// The value, or rtf::InvalidArgument with the reason (the throwing spelling).
template <class T>
T value_or_fail(Verdict<T>&& verdict) {
  if (!verdict.value) fail(verdict.function, verdict.why);
  return std::move(*verdict.value);
}

}  // namespace detail
}  // namespace rtf

/// RTF_ASSERT(cond): checked in debug builds only (it is `assert`), used by the
/// `*_unchecked` factories whose callers promise valid input.
#define RTF_ASSERT(cond) assert(cond)
