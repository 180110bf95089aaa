// fnv1a64 against the published FNV-1a 64 test vectors (Fowler, Noll, Vo), bytes above 0x7f and
// embedded NULs included, so that hashes written into files do not depend on the toolchain.
#include "imitate/core/stable_hash.hpp"

#include <gtest/gtest.h>

#include <string>

namespace imitate {
namespace {

TEST(StableHash, KnownVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(fnv1a64Hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64Hex("foobar"), "85944171f73967e8");
}

TEST(StableHash, EveryByteCountsUnsigned) {
  // A signed char would sign-extend 0xff before the xor; the embedded NUL must not end the text.
  const std::string bytes("\xff\0x", 3);
  EXPECT_EQ(fnv1a64Hex(bytes), "f920b11be415a916");
  EXPECT_NE(fnv1a64Hex(std::string("a\0", 2)), fnv1a64Hex("a"));
}

TEST(StableHash, HexIsSixteenLowerCaseDigits) {
  for (const char* s : {"", "a", "foobar", "imitate"}) {
    const std::string h = fnv1a64Hex(s);
    ASSERT_EQ(h.size(), 16u) << s;
    for (char c : h) EXPECT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << h;
    EXPECT_EQ(std::stoull(h, nullptr, 16), fnv1a64(s));
  }
}

}  // namespace
}  // namespace imitate
