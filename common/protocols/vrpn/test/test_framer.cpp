#include <gtest/gtest.h>

#include <random>

#include "golden.hpp"
#include "pogo/protocols/bytes.hpp"
#include "pogo/vrpn/framer.hpp"

namespace pogo::vrpn {
namespace {

using golden::Bytes;

// Descriptions, a report, an empty-bodied message and an odd-sized body: every padding case.
Bytes stream() {
  const Bytes empty = *encode_message({{1, 2}, 0, 3, {}}, 3);
  const Bytes odd = *encode_message({{4, 5}, 2, 9, Bytes{1, 2, 3}}, 4);
  return golden::concat({&golden::kSenderCf1, &golden::kTypePosQuat, &golden::kPosQuatCf1, &empty, &odd});
}

std::vector<Message> expected() {
  std::vector<Message> out;
  for (const Bytes* b : {&golden::kSenderCf1, &golden::kTypePosQuat, &golden::kPosQuatCf1}) out.push_back(*decode_message(*b));
  out.push_back(Message{{1, 2}, 0, 3, {}});
  out.push_back(Message{{4, 5}, 2, 9, {1, 2, 3}});
  return out;
}

std::vector<Message> drain(Framer& f) {
  std::vector<Message> out;
  while (true) {
    auto m = f.next();
    EXPECT_TRUE(m) << m.error().message;
    if (!m || !m->has_value()) return out;
    out.push_back(std::move(**m));
  }
}

TEST(VrpnFramer, OneByteAtATime) {
  const Bytes s = stream();
  Framer f;
  std::vector<Message> got;
  for (const std::uint8_t b : s) {
    f.feed(std::span(&b, 1));
    for (auto& m : drain(f)) got.push_back(std::move(m));
  }
  EXPECT_EQ(got, expected());
  EXPECT_EQ(f.buffered_bytes(), 0U);
}

TEST(VrpnFramer, ArbitraryChunks) {
  const Bytes s = stream();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Framer f;
    std::vector<Message> got;
    for (std::size_t at = 0; at < s.size();) {
      const std::size_t n = std::min<std::size_t>(s.size() - at, std::uniform_int_distribution<std::size_t>(0, 40)(rng));
      f.feed(std::span(s).subspan(at, n));
      at += n;
      for (auto& m : drain(f)) got.push_back(std::move(m));
    }
    ASSERT_EQ(got, expected()) << trial;
  }
}

TEST(VrpnFramer, WholeStreamAtOnce) {
  Framer f;
  const Bytes s = stream();
  f.feed(s);
  EXPECT_EQ(drain(f), expected());
  EXPECT_FALSE(f.failed());
}

TEST(VrpnFramer, WaitsForTheRestOfAMessage) {
  Framer f;
  f.feed(std::span(golden::kPosQuatCf1).first(golden::kPosQuatCf1.size() - 1));
  const auto m = f.next();
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->has_value());
  EXPECT_EQ(f.buffered_bytes(), golden::kPosQuatCf1.size() - 1);
}

TEST(VrpnFramer, AbsurdLengthFailsAtOnceAndStaysFailed) {
  proto::ByteWriter w;
  w.be(std::uint32_t{0xFFFFFFF0}).zeros(20);
  Framer f;
  f.feed(golden::kSenderCf1);
  f.feed(w.data());
  auto first = f.next();
  ASSERT_TRUE(first && first->has_value());
  const auto bad = f.next();
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, Errc::kOversized);
  // No resynchronisation: later good bytes do not revive the stream.
  f.feed(golden::kPosQuatCf1);
  EXPECT_FALSE(f.next());
  EXPECT_TRUE(f.failed());
}

TEST(VrpnFramer, LengthBelowHeaderFails) {
  proto::ByteWriter w;
  w.be(std::uint32_t{8}).zeros(20);
  Framer f;
  f.feed(w.data());
  EXPECT_EQ(f.next().error().code, Errc::kBadValue);
}

TEST(VrpnFramer, ConfigurableCap) {
  Framer f(64);
  f.feed(golden::kPosQuatCf1);  // 88 bytes
  EXPECT_EQ(f.next().error().code, Errc::kOversized);
}

TEST(VrpnFramer, StaysCorrectAcrossCompaction) {
  // A partial message is always left behind, so the buffer never empties and must be compacted.
  Framer f;
  const Bytes& one = golden::kPosQuatCf1;
  f.feed(std::span(one).first(10));
  std::size_t count = 0;
  for (int i = 0; i < 2000; ++i) {
    f.feed(std::span(one).subspan(10));
    f.feed(std::span(one).first(10));
    const auto got = drain(f);
    ASSERT_EQ(got.size(), 1U);
    EXPECT_EQ(got[0], *decode_message(one));
    EXPECT_EQ(f.buffered_bytes(), 10U);
    count += got.size();
  }
  EXPECT_EQ(count, 2000U);
}

}  // namespace
}  // namespace pogo::vrpn
