#include "imitate/core/error.hpp"

namespace imitate {

void checkSize(const char* what, long expected, long actual) {
  if (expected != actual) {
    throw std::invalid_argument(std::string(what) + ": expected size " + std::to_string(expected) +
                                ", got " + std::to_string(actual));
  }
}

void checkArgument(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace imitate
