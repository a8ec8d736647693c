// The message envelope and the version bytes.
#include <gtest/gtest.h>

#include "pogo/natnet/message.hpp"
#include "pogo/natnet/version.hpp"

namespace pogo::natnet {
namespace {

TEST(Message, SplitsHeaderAndPayload) {
  const Bytes d{7, 0, 2, 0, 0xAA, 0xBB};
  const auto m = split_message(d);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->id, 7);
  ASSERT_EQ(m->payload.size(), 2u);
  EXPECT_EQ(m->payload[1], 0xBB);
}

TEST(Message, PayloadLengthMustMatchTheDatagram) {
  EXPECT_EQ(split_message(Bytes{}).error().code, proto::Errc::kTruncated);
  EXPECT_EQ(split_message(Bytes{7, 0, 2}).error().code, proto::Errc::kTruncated);
  EXPECT_EQ(split_message(Bytes{7, 0, 3, 0, 1, 2}).error().code, proto::Errc::kTruncated);
  EXPECT_EQ(split_message(Bytes{7, 0, 1, 0, 1, 2}).error().code, proto::Errc::kOversized);
  // What OptiTrack's Python client sends: a zero length and a stray NUL.
  EXPECT_EQ(split_message(Bytes{10, 0, 0, 0, 0}).error().code, proto::Errc::kOversized);
}

TEST(Message, FramesPayloadsUpTo64KiB) {
  const Bytes big(kMaxPayloadBytes, 1);
  const auto ok = frame_message(MessageId::kMessageString, big);
  ASSERT_TRUE(ok);
  EXPECT_EQ((*ok)[2], 0xFF);
  EXPECT_EQ((*ok)[3], 0xFF);
  const Bytes too_big(kMaxPayloadBytes + 1, 1);
  EXPECT_EQ(frame_message(MessageId::kMessageString, too_big).error().code, proto::Errc::kOversized);
}

TEST(Version, KnowsFourBitstreams) {
  for (const Bitstream b : kAllBitstreams) EXPECT_EQ(*bitstream_from(version_bytes(b)), b);
  EXPECT_EQ(*bitstream_from({4, 1, 7, 9}), Bitstream::k4_1);  // build and revision do not matter
  EXPECT_EQ(bitstream_from({2, 9, 0, 0}).error().code, proto::Errc::kBadVersion);
  EXPECT_EQ(bitstream_from({4, 2, 0, 0}).error().code, proto::Errc::kBadVersion);
  EXPECT_EQ(bitstream_from({0, 0, 0, 0}).error().code, proto::Errc::kBadVersion);
  EXPECT_STREQ(bitstream_name(Bitstream::k3_1), "3.1");
}

TEST(Version, LayoutFeatures) {
  EXPECT_FALSE(has_marker_names_in_descriptions(Bitstream::k3_1));
  EXPECT_TRUE(has_marker_names_in_descriptions(Bitstream::k4_0));
  EXPECT_FALSE(has_byte_counts(Bitstream::k4_0));
  EXPECT_TRUE(has_byte_counts(Bitstream::k4_1));
  EXPECT_TRUE(has_assets(Bitstream::k4_1));
  EXPECT_FALSE(has_precision_timestamp(Bitstream::k4_0));
  EXPECT_TRUE(has_precision_timestamp(Bitstream::k4_1));
}

}  // namespace
}  // namespace pogo::natnet
