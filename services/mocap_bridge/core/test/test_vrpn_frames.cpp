// VRPN reports gathered into mocap frames: one frame per period whatever the reads were, a vehicle lost only when
// its period passed without its report.
#include <gtest/gtest.h>

#include <cmath>

#include "pogo/mocap_bridge/vrpn_frames.hpp"

namespace pogo::mocap_bridge {
namespace {

constexpr graph::StampNs kMs = 1'000'000;

vrpn::Pose report(std::uint32_t vehicle, double x = 0.0) {
  vrpn::Pose p;
  p.vehicle_id = vehicle;
  p.position_m = {x, 0.0, 0.3};
  return p;
}

std::vector<std::uint32_t> ids(const std::vector<vrpn::Pose>& frame) {
  std::vector<std::uint32_t> out;
  for (const auto& p : frame) out.push_back(p.vehicle_id);
  return out;
}

TEST(VrpnFrames, TwoTrackersSentApartMakeOneFrame) {
  VrpnFrames f({1, 2}, 1.0 / 120);
  EXPECT_TRUE(f.add({report(1)}, 0).empty()) << "vehicle 2's report is still to come in this period";
  EXPECT_EQ(f.deadline_ns(), 8'333'333);
  const auto closed = f.add({report(2)}, 1 * kMs);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(ids(closed[0]), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_FALSE(f.deadline_ns());
}

TEST(VrpnFrames, AVehicleMissingForAWholePeriodIsLeftOut) {
  VrpnFrames f({1, 2}, 1.0 / 120);
  EXPECT_TRUE(f.add({report(1)}, 0).empty());
  EXPECT_FALSE(f.due(8 * kMs));
  const auto late = f.due(9 * kMs);
  ASSERT_TRUE(late);
  EXPECT_EQ(ids(*late), (std::vector<std::uint32_t>{1}));
}

TEST(VrpnFrames, AVehiclesNextReportBeginsTheNextFrame) {
  VrpnFrames f({1, 2}, 1.0 / 60);
  EXPECT_TRUE(f.add({report(1, 0.1)}, 0).empty());
  // Vehicle 1 again before vehicle 2 (its tracker slower): the first frame closes with vehicle 1 alone.
  const auto closed = f.add({report(1, 0.2), report(2)}, 8 * kMs);
  ASSERT_EQ(closed.size(), 2u);
  EXPECT_EQ(ids(closed[0]), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(closed[0][0].position_m[0], 0.1);
  EXPECT_EQ(ids(closed[1]), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(closed[1][0].position_m[0], 0.2);
}

TEST(VrpnFrames, ABatchOfEveryTrackerIsOneFrame) {
  VrpnFrames f({1, 2, 3}, 0.01);
  const auto closed = f.add({report(3), report(1), report(2)}, 0);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(closed[0].size(), 3u);
}

TEST(VrpnFrames, AnOverdueFrameIsClosedBeforeTheNewReports) {
  VrpnFrames f({1, 2}, 0.01);
  EXPECT_TRUE(f.add({report(1)}, 0).empty());
  const auto closed = f.add({report(2)}, 20 * kMs);
  ASSERT_EQ(closed.size(), 1u) << "vehicle 2's report opens the next frame";
  EXPECT_EQ(ids(closed[0]), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(f.deadline_ns(), 30 * kMs);
}

TEST(VrpnFrames, ConstructorValidates) {
  EXPECT_THROW(VrpnFrames({}, 0.01), std::invalid_argument);
  EXPECT_THROW(VrpnFrames({1}, 0.0), std::invalid_argument);
  EXPECT_THROW(VrpnFrames({1}, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::mocap_bridge
