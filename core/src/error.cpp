#include "imitate/core/error.hpp"

namespace imitate::detail {

void throwSizeMismatch(const char* what, long expected, long actual) {
  throw std::invalid_argument(std::string(what) + ": expected size " + std::to_string(expected) +
                              ", got " + std::to_string(actual));
}

void throwInvalidArgument(const char* what) { throw std::invalid_argument(what); }

void throwInvalidArgument(const std::string& what) { throw std::invalid_argument(what); }

}  // namespace imitate::detail
