// The body of every harness: the input as text through one entry point; a rejection
// (imitate::InputError) is a normal outcome, anything else escapes and libFuzzer reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "entry_points.hpp"
#include "imitate/core/error.hpp"

#define IMITATE_FUZZ_TARGET(entry)                                                    \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    try {                                                                             \
      entry(std::string(reinterpret_cast<const char*>(data), size));                  \
    } catch (const imitate::InputError&) {                                            \
    }                                                                                 \
    return 0;                                                                         \
  }
