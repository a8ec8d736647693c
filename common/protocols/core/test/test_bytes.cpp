#include <gtest/gtest.h>

#include "pogo/protocols/bytes.hpp"

namespace pogo::proto {
namespace {

TEST(Bytes, RoundTripBothByteOrders) {
  ByteWriter w;
  w.le<std::uint16_t>(0x1234).be<std::uint32_t>(0xA1B2C3D4u).le<float>(1.5f).be<double>(-2.25).le<std::int16_t>(-2).cstring("rb");
  const std::vector<std::uint8_t> expect_head{0x34, 0x12, 0xA1, 0xB2, 0xC3, 0xD4};
  EXPECT_TRUE(std::equal(expect_head.begin(), expect_head.end(), w.data().begin()));
  ByteReader r(w.data());
  std::uint16_t a = 0;
  std::uint32_t b = 0;
  float c = 0;
  double d = 0;
  std::int16_t e = 0;
  std::string s;
  EXPECT_TRUE(r.le(a) && r.be(b) && r.le(c) && r.be(d) && r.le(e) && r.cstring(s, 16));
  EXPECT_EQ(a, 0x1234);
  EXPECT_EQ(b, 0xA1B2C3D4u);
  EXPECT_EQ(c, 1.5f);
  EXPECT_EQ(d, -2.25);
  EXPECT_EQ(e, -2);
  EXPECT_EQ(s, "rb");
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(Bytes, FailuresAreStickyAndNeverReadPastTheEnd) {
  const std::vector<std::uint8_t> three{1, 2, 3};
  ByteReader r(three);
  std::uint32_t big = 7;
  EXPECT_FALSE(r.le(big));
  EXPECT_EQ(big, 7u);
  std::uint8_t small = 0;
  EXPECT_FALSE(r.le(small)) << "a failed reader stays failed";
  EXPECT_FALSE(r.ok());
}

TEST(Bytes, CstringNeedsItsTerminatorWithinTheLimit) {
  const std::vector<std::uint8_t> unterminated{'a', 'b', 'c'};
  std::string s;
  EXPECT_FALSE(ByteReader(unterminated).cstring(s, 10));
  const std::vector<std::uint8_t> long_name{'a', 'b', 'c', 0};
  EXPECT_FALSE(ByteReader(long_name).cstring(s, 2));
  EXPECT_TRUE(ByteReader(long_name).cstring(s, 3));
}

TEST(Bytes, EmptyBuffersAreHandledWithoutTouchingTheirStorage) {
  // A default span has a null data pointer: found by libFuzzer under UBSan (memchr on null).
  ByteReader empty{std::span<const std::uint8_t>{}};
  std::string s;
  EXPECT_FALSE(empty.cstring(s, 8));
  ByteReader again{std::span<const std::uint8_t>{}};
  EXPECT_TRUE(again.bytes(std::span<std::uint8_t>{}));
  EXPECT_TRUE(again.skip(0));
}

TEST(Bytes, PatchRewritesALengthField) {
  ByteWriter w;
  w.le<std::uint16_t>(0).le<std::uint16_t>(0).zeros(5);
  w.patch_le<std::uint16_t>(2, static_cast<std::uint16_t>(w.size() - 4));
  EXPECT_EQ(w.data()[2], 5);
}

}  // namespace
}  // namespace pogo::proto
