// rtf/error.hpp: the exception rtf throws on bad input, the one place it is thrown from, and
// the debug-only assertion.
#pragma once

#include <cassert>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace rtf {

/// Thrown by every checked factory (`from_matrix`, `rot`, ...) when its input is not
/// what the function documents: a non-orthonormal matrix, a reflection, NaN or Inf, a
/// zero axis. The message names the function, the defect and its size. Every checked
/// factory has a `try_` twin returning std::optional instead.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// RTF_COLD: for the functions that build and throw error messages. Kept out of line, so that
/// the many frame-typed factories that may fail do not each carry a copy of that code.
#if defined(__GNUC__) || defined(__clang__)
#define RTF_COLD __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define RTF_COLD __declspec(noinline)
#else
#define RTF_COLD
#endif

namespace detail {

/// Every failed check of rtf ends here: it throws rtf::InvalidArgument with `message`.
[[noreturn]] RTF_COLD inline void fail(const std::string& message) { throw InvalidArgument(message); }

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
