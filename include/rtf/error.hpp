// rtf/error.hpp: the exception rtf throws on bad input, and its debug-only assertion.
#pragma once

#include <cassert>
#include <stdexcept>

namespace rtf {

/// Thrown by every checked factory (`from_matrix`, `rot`, ...) when its input is not
/// what the function documents: a non-orthonormal matrix, a reflection, NaN or Inf, a
/// zero axis. The message names the function, the defect and its size.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace rtf

/// RTF_ASSERT(cond): checked in debug builds only (it is `assert`), used by the
/// `*_unchecked` factories whose callers promise valid input.
#define RTF_ASSERT(cond) assert(cond)
