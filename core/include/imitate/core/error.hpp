// Error types and argument checks shared by every layer.
//
// Misuse of the API (a vector of the wrong size, an option out of range) throws
// std::invalid_argument. Bad input read from a file or the command line throws InputError, whose
// message names the file, line or field; the CLI turns both into a message on stderr and a
// non-zero exit.
#pragma once

#include <stdexcept>
#include <string>

namespace imitate {

/// Bad data from outside the program: a malformed file, a NaN, a start inside an obstacle.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws std::invalid_argument "<what>: expected size <expected>, got <actual>" unless equal.
void checkSize(const char* what, long expected, long actual);

/// Throws std::invalid_argument naming `what` unless `ok`.
void checkArgument(bool ok, const std::string& what);

}  // namespace imitate
