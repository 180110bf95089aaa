// Error types and argument checks shared by every layer.
//
// Misuse of the API (a vector of the wrong size, an option out of range) throws
// std::invalid_argument. Bad input read from a file or the command line throws InputError, whose
// message names the file, line or field; the CLI turns both into a message on stderr and a
// non-zero exit.
//
// The checks sit in per-step and per-rollout paths, which must not touch the heap: a check builds
// its message only when it fails (as Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE does). Pass a
// string literal to checkArgument, or use IMITATE_CHECK when the message has to be composed.
#pragma once

#include <stdexcept>
#include <string>

namespace imitate {

/// Bad data from outside the program: a malformed file, a NaN, a start inside an obstacle.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// Throws std::invalid_argument "<what>: expected size <expected>, got <actual>".
[[noreturn]] void throwSizeMismatch(const char* what, long expected, long actual);
/// Throws std::invalid_argument(what).
[[noreturn]] void throwInvalidArgument(const char* what);
[[noreturn]] void throwInvalidArgument(const std::string& what);
}  // namespace detail

/// Throws std::invalid_argument "<what>: expected size <expected>, got <actual>" unless equal.
/// Formats nothing unless the sizes differ.
inline void checkSize(const char* what, long expected, long actual) {
  if (expected != actual) detail::throwSizeMismatch(what, expected, actual);
}

/// Throws std::invalid_argument(what) unless `ok`; builds no string unless it throws.
inline void checkArgument(bool ok, const char* what) {
  if (!ok) detail::throwInvalidArgument(what);
}

/// For a message that already exists (e.g. the `why` an isValid(&why) filled in).
inline void checkArgument(bool ok, const std::string& what) {
  if (!ok) detail::throwInvalidArgument(what);
}

/// A message composed at the call ("..." + name) would be built on every call, failing or not:
/// use IMITATE_CHECK(ok, "..." + name), which composes it only on failure.
void checkArgument(bool ok, std::string&& what) = delete;

}  // namespace imitate

/// Throws std::invalid_argument(msg_expr) unless `cond`; evaluates msg_expr (a const char* or a
/// std::string expression) only when `cond` is false.
#define IMITATE_CHECK(cond, msg_expr)                               \
  do {                                                              \
    if (!(cond)) ::imitate::detail::throwInvalidArgument(msg_expr); \
  } while (false)

/// checkSize with a composed `what_expr` (const char* or std::string), evaluated only on a
/// mismatch.
#define IMITATE_CHECK_SIZE(what_expr, expected, actual)                                       \
  do {                                                                                        \
    const long imitate_expected_ = (expected), imitate_actual_ = (actual);                    \
    if (imitate_expected_ != imitate_actual_)                                                 \
      ::imitate::detail::throwSizeMismatch(std::string(what_expr).c_str(), imitate_expected_, \
                                           imitate_actual_);                                  \
  } while (false)
