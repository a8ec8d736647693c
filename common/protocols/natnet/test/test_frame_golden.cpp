// FRAMEOFDATA against wire images written by hand from the documented layouts, one per bitstream.
#include <gtest/gtest.h>

#include "golden.hpp"
#include "param_name.hpp"
#include "pogo/natnet/frame.hpp"

namespace pogo::natnet {
namespace {

class FrameGolden : public ::testing::TestWithParam<Bitstream> {};

TEST_P(FrameGolden, FullFrameDecodesAndSkipsEveryOtherList) {
  const Bitstream v = GetParam();
  const Bytes bytes = test::golden_full_frame(v);
  EXPECT_EQ(bytes.size() - kHeaderBytes,
            has_byte_counts(v) ? test::kFullFramePayloadBytes41 : test::kFullFramePayloadBytes3x);

  const auto f = decode_frame(bytes, v);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->frame_number, 1234);
  ASSERT_EQ(f->rigid_bodies.size(), 2u);
  const RigidBody& a = f->rigid_bodies[0];
  EXPECT_EQ(a.id, 7);
  EXPECT_EQ(a.position_m, (Vec3{0.5f, 1.25f, -0.75f}));
  EXPECT_EQ(a.orientation, (Quat{0.0f, 0.6f, 0.0f, 0.8f}));
  EXPECT_FLOAT_EQ(a.mean_error_m, 0.001f);
  EXPECT_TRUE(a.tracking_valid());
  EXPECT_EQ(f->rigid_bodies[1].id, 9);
  EXPECT_FALSE(f->rigid_bodies[1].tracking_valid());

  SkippedCounts expected;
  expected.marker_sets = 1;
  expected.unlabeled_markers = 1;
  expected.skeletons = 1;
  expected.assets = has_assets(v) ? 1 : 0;
  expected.labeled_markers = 2;
  expected.force_plates = 1;
  expected.devices = 1;
  EXPECT_EQ(f->skipped, expected);

  EXPECT_EQ(f->timing.timecode, 0x01020304u);
  EXPECT_EQ(f->timing.timecode_sub, 5u);
  EXPECT_EQ(f->timing.timestamp_s, 12.5);
  EXPECT_EQ(f->timing.camera_mid_exposure_ticks, 1000u);
  EXPECT_EQ(f->timing.camera_data_received_ticks, 2000u);
  EXPECT_EQ(f->timing.transmit_ticks, 3000u);
  EXPECT_EQ(f->timing.precision_timestamp_s, has_precision_timestamp(v) ? 1'700'000'000u : 0u);
  EXPECT_EQ(f->timing.precision_timestamp_fraction, has_precision_timestamp(v) ? 0x80000000u : 0u);
  EXPECT_EQ(f->params, kFrameRecording);
  EXPECT_EQ(f->end_of_data, 0);
}

TEST_P(FrameGolden, EncoderWritesTheDocumentedBytes) {
  const Bitstream v = GetParam();
  const Bytes golden = test::golden_rigid_body_frame(v);
  const auto decoded = decode_frame(golden, v);
  ASSERT_TRUE(decoded) << decoded.error().message;
  const auto encoded = encode(*decoded, v);
  ASSERT_TRUE(encoded) << encoded.error().message;
  EXPECT_EQ(*encoded, golden);
}

INSTANTIATE_TEST_SUITE_P(AllBitstreams, FrameGolden, ::testing::ValuesIn(kAllBitstreams),
                         test::bitstream_param_name);

}  // namespace
}  // namespace pogo::natnet
