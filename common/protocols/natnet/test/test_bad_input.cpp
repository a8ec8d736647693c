// Decoders are total: truncated, oversized, wrong-version and garbage input is an Error, never a crash,
// an out-of-bounds read or an unbounded allocation (the sanitizer and fuzz builds check the latter).
#include <gtest/gtest.h>

#include <random>

#include "golden.hpp"
#include "param_name.hpp"
#include "pogo/natnet/dispatch.hpp"

namespace pogo::natnet {
namespace {

using proto::Errc;

/// The first `payload_bytes` of a message's payload behind a header that agrees with them, so the
/// payload decoder itself (not the envelope check) has to notice the cut.
Bytes cut(const Bytes& message, std::size_t payload_bytes) {
  Bytes out(message.begin(), message.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes + payload_bytes));
  out[2] = static_cast<std::uint8_t>(payload_bytes);
  out[3] = static_cast<std::uint8_t>(payload_bytes >> 8);
  return out;
}

/// Overwrites the int32 at a payload offset.
Bytes with_i32(Bytes message, std::size_t payload_offset, std::int32_t value) {
  for (std::size_t i = 0; i < 4; ++i) {
    const auto bits = static_cast<std::uint32_t>(value);
    message[kHeaderBytes + payload_offset + i] = static_cast<std::uint8_t>(bits >> (8 * i));
  }
  return message;
}

class BadInput : public ::testing::TestWithParam<Bitstream> {};

TEST_P(BadInput, EveryTruncationOfAFrameFails) {
  const Bitstream v = GetParam();
  const Bytes full = test::golden_full_frame(v);
  const std::size_t n = full.size() - kHeaderBytes;
  for (std::size_t len = 0; len < n; ++len) {
    EXPECT_FALSE(decode_frame(cut(full, len), v)) << "payload cut at " << len;
    const Bytes prefix(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes + len));
    EXPECT_FALSE(decode_frame(prefix, v)) << "datagram cut at " << len;
  }
}

TEST_P(BadInput, EveryTruncationOfAModelDefFails) {
  const Bitstream v = GetParam();
  const Bytes full = test::golden_model_def(v);
  for (std::size_t len = 0; len < full.size() - kHeaderBytes; ++len) {
    EXPECT_FALSE(decode_model_def(cut(full, len), v)) << "payload cut at " << len;
  }
}

TEST_P(BadInput, TrailingBytesAfterTheEndOfData) {
  const Bitstream v = GetParam();
  Bytes frame = test::golden_rigid_body_frame(v);
  frame.push_back(0);
  frame[2] = static_cast<std::uint8_t>(frame[2] + 1);
  EXPECT_EQ(decode_frame(frame, v).error().code, Errc::kOversized);
}

TEST_P(BadInput, OversizedAndNegativeCounts) {
  const Bitstream v = GetParam();
  const Bytes frame = test::golden_rigid_body_frame(v);
  // Rigid-body count sits after the frame number and two empty lists.
  const std::size_t rb_count = 4 + 2 * (has_byte_counts(v) ? 8 : 4);
  EXPECT_EQ(decode_frame(with_i32(frame, rb_count, 4097), v).error().code, Errc::kOversized);
  EXPECT_EQ(decode_frame(with_i32(frame, rb_count, 1000), v).error().code, Errc::kTruncated);
  EXPECT_EQ(decode_frame(with_i32(frame, rb_count, -1), v).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_frame(with_i32(frame, rb_count, 0x7FFFFFFF), v).error().code, Errc::kOversized);
  EXPECT_EQ(decode_frame(with_i32(frame, 4, 60000), v).error().code, Errc::kTruncated);  // marker sets

  const Bytes model = test::golden_model_def(v);
  EXPECT_EQ(decode_model_def(with_i32(model, 0, 5000), v).error().code, Errc::kOversized);
  EXPECT_EQ(decode_model_def(with_i32(model, 0, -3), v).error().code, Errc::kBadValue);
}

TEST_P(BadInput, UnknownDescriptionTypes) {
  const Bitstream v = GetParam();
  test::Golden g;
  g.i32(1).i32(42);
  if (has_byte_counts(v)) g.i32(1);
  g.u8(0);  // one byte of body
  const auto r = decode_model_def(g.message(MessageId::kModelDef), v);
  if (has_byte_counts(v)) {
    ASSERT_TRUE(r) << r.error().message;  // sized, so stepped over
    EXPECT_EQ(r->skipped_descriptions, 1u);
  } else {
    EXPECT_EQ(r.error().code, Errc::kUnknownType);
  }
}

TEST_P(BadInput, GarbageNeverCrashes) {
  const Bitstream v = GetParam();
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 600);
  int truncated_seen = 0;
  for (int i = 0; i < 2000; ++i) {
    Bytes junk(length(rng));
    for (auto& b : junk) b = static_cast<std::uint8_t>(byte(rng));
    // Half of them with a consistent header, so the payload decoders see the junk.
    if (junk.size() >= kHeaderBytes && (i % 2) == 0) {
      junk[0] = static_cast<std::uint8_t>(i % 11);
      junk[1] = 0;
      junk[2] = static_cast<std::uint8_t>(junk.size() - kHeaderBytes);
      junk[3] = static_cast<std::uint8_t>((junk.size() - kHeaderBytes) >> 8);
    }
    // Total: every call returns, an error always says what is wrong, and a message whose header declares more
    // bytes than arrived (or that has no whole header) is never decoded.
    const bool truncated =
        junk.size() < kHeaderBytes || static_cast<std::size_t>(junk[2] | (junk[3] << 8)) + kHeaderBytes > junk.size();
    const auto check = [&](const auto& r, const char* decoder) {
      if (!r) {
        EXPECT_FALSE(r.error().message.empty()) << decoder << " on junk " << i;
      } else {
        EXPECT_FALSE(truncated) << decoder << " decoded a truncated message (junk " << i << ")";
      }
    };
    check(decode_server_message(junk, v), "decode_server_message");
    check(decode_client_message(junk), "decode_client_message");
    check(decode_frame(junk, v), "decode_frame");
    check(decode_model_def(junk, v), "decode_model_def");
    truncated_seen += truncated ? 1 : 0;
  }
  // The junk exercised both paths: truncated messages, and whole ones that reached the payload decoders.
  EXPECT_GT(truncated_seen, 500);
  EXPECT_LT(truncated_seen, 2000);
}

INSTANTIATE_TEST_SUITE_P(AllBitstreams, BadInput, ::testing::ValuesIn(kAllBitstreams), test::bitstream_param_name);

TEST(BadInputVersions, AFrameReadWithTheWrongLayoutFails) {
  // 3.0, 3.1 and 4.0 frames share one layout; 4.1 differs from all of them.
  for (const Bitstream other : {Bitstream::k3_0, Bitstream::k3_1, Bitstream::k4_0}) {
    EXPECT_FALSE(decode_frame(test::golden_full_frame(Bitstream::k4_1), other));
    EXPECT_FALSE(decode_frame(test::golden_full_frame(other), Bitstream::k4_1));
    EXPECT_FALSE(decode_model_def(test::golden_model_def(Bitstream::k4_1), other));
    EXPECT_FALSE(decode_model_def(test::golden_model_def(other), Bitstream::k4_1));
  }
  // Marker names make 4.0 descriptions differ from 3.x ones.
  EXPECT_FALSE(decode_model_def(test::golden_model_def(Bitstream::k4_0), Bitstream::k3_1));
  EXPECT_FALSE(decode_model_def(test::golden_model_def(Bitstream::k3_1), Bitstream::k4_0));
}

TEST(BadInputVersions, ByteCountsMustMatchTheirBodies) {
  const Bytes frame = test::golden_full_frame(Bitstream::k4_1);
  // The marker-set byte count follows the frame number and the marker-set count.
  EXPECT_EQ(decode_frame(with_i32(frame, 8, 30), Bitstream::k4_1).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_frame(with_i32(frame, 8, 10000), Bitstream::k4_1).error().code, Errc::kTruncated);
  EXPECT_EQ(decode_frame(with_i32(frame, 8, -1), Bitstream::k4_1).error().code, Errc::kBadValue);
  const Bytes model = test::golden_model_def(Bitstream::k4_1);
  EXPECT_EQ(decode_model_def(with_i32(model, 8, 13), Bitstream::k4_1).error().code, Errc::kBadValue);
}

TEST(BadInputControl, ServerInfo) {
  const Bytes good = test::golden_server_info();
  EXPECT_EQ(decode_server_info(cut(good, kServerInfoPayloadBytes - 1)).error().code, Errc::kTruncated);
  Bytes no_nul = good;
  for (std::size_t i = 0; i < 256; ++i) no_nul[kHeaderBytes + i] = 'x';
  EXPECT_EQ(decode_server_info(no_nul).error().code, Errc::kBadValue);
  Bytes bad_bool = good;
  bad_bool[kHeaderBytes + 256 + 8 + 8 + 2] = 2;
  EXPECT_EQ(decode_server_info(bad_bool).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_server_info(test::golden_connect()).error().code, Errc::kUnknownType);
  ServerInfo old = *decode_server_info(good);
  old.natnet_version = {2, 10, 0, 0};
  EXPECT_EQ(old.bitstream().error().code, Errc::kBadVersion);
}

TEST(BadInputControl, ConnectAndRequests) {
  const Bytes good = test::golden_connect();
  EXPECT_FALSE(decode_connect(cut(good, 268)));  // too short for options, too long for a bare name
  Bytes padded = good;
  padded.push_back(0);
  padded[2] = static_cast<std::uint8_t>(padded[2] + 1);
  EXPECT_EQ(decode_connect(padded).error().code, Errc::kOversized);
  EXPECT_EQ(decode_keep_alive(Bytes{10, 0, 1, 0, 0}).error().code, Errc::kOversized);
  EXPECT_EQ(decode_model_def_request(Bytes{4, 0, 2, 0, 0, 0}).error().code, Errc::kTruncated);
  EXPECT_EQ(decode_message_string(Bytes{8, 0, 2, 0, 'h', 'i'}).error().code, Errc::kTruncated);
  EXPECT_EQ(decode_message_string(Bytes{8, 0, 3, 0, 'h', 0, 'i'}).error().code, Errc::kOversized);
  EXPECT_EQ(decode_client_message(Bytes{2, 0, 0, 0}).error().code, Errc::kUnknownType);
  EXPECT_EQ(decode_server_message(Bytes{0, 0, 0, 0}, Bitstream::k4_1).error().code, Errc::kUnknownType);
}

TEST(BadInputControl, LongNamesAreRejected) {
  test::Golden g;  // a marker-set name of 300 characters in a 3.0 frame
  g.i32(1).i32(1).str(std::string(300, 'n')).i32(0);
  EXPECT_EQ(decode_frame(g.message(MessageId::kFrameOfData), Bitstream::k3_0).error().code, Errc::kOversized);
}

TEST(BadInputEncoders, RefuseWhatTheWireCannotCarry) {
  ModelDef long_name;
  long_name.rigid_bodies.push_back(RigidBodyDescription{std::string(kMaxNameLength + 1, 'x'), 1, -1, {}, {}});
  EXPECT_EQ(encode(long_name, Bitstream::k4_1).error().code, Errc::kOutOfRange);
  ModelDef inner_nul;
  inner_nul.rigid_bodies.push_back(RigidBodyDescription{std::string("a\0b", 3), 1, -1, {}, {}});
  EXPECT_EQ(encode(inner_nul, Bitstream::k3_0).error().code, Errc::kBadValue);

  FrameOfData too_many;
  too_many.rigid_bodies.resize(kMaxRigidBodies + 1);
  EXPECT_EQ(encode(too_many, Bitstream::k4_1).error().code, Errc::kOversized);
  FrameOfData too_big;
  too_big.rigid_bodies.resize(2000);  // 76,000 bytes
  EXPECT_EQ(encode(too_big, Bitstream::k3_0).error().code, Errc::kOversized);

  ServerInfo s;
  s.app_name = std::string(256, 'm');
  EXPECT_EQ(encode(s).error().code, Errc::kOutOfRange);
  EXPECT_EQ(encode(MessageString{std::string(kMaxPayloadBytes, 'x')}).error().code, Errc::kOutOfRange);
}

}  // namespace
}  // namespace pogo::natnet
