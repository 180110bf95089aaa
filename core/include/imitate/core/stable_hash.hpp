// A content hash that is the same on every platform, compiler and standard library, for hashes
// written into files and records (the problem hash, the experiment spec hash). std::hash gives
// no such promise.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace imitate {

/// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over the bytes of `text`.
std::uint64_t fnv1a64(std::string_view text);

/// fnv1a64(text) as 16 lower-case hex digits, zero-padded ("" -> "cbf29ce484222325").
std::string fnv1a64Hex(std::string_view text);

}  // namespace imitate
