#include <gtest/gtest.h>

#include "pogo/graph/service_names.hpp"

#include <cmath>
#include <limits>

#include "pogo/crtp/codec.hpp"
#include "radio_bridge_test_support.hpp"

namespace pogo::radio_bridge {
namespace {

using graph::CommandKind;
using test::Bytes;
using test::command;
using test::kMs;
using test::kT0;
using test::wires;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct Bridge : ::testing::Test {
  RadioBridge bridge{test::shipped(), test::kVehicle};
  std::vector<Bytes> send(const graph::ControlCommand& c, std::int64_t now_ns) { return wires(bridge.on_command(c, now_ns)); }
  std::vector<Bytes> fly(std::int64_t t) { return send(command(CommandKind::kFly, t), t); }
};

TEST_F(Bridge, FlyCommandGivesExactRpytBytesAfterTheUnlock) {
  const ThrustCurve curve{ThrustCurveParams{}};
  const double thrust_n = 4 * curve.grams(30000) * kNewtonsPerGram;
  const auto out = send(command(CommandKind::kFly, kT0, thrust_n, M_PI / 36, -M_PI / 18, M_PI / 4), kT0 + 1 * kMs);
  // roll 5 deg = 0x40A00000; pitch -10 deg goes out as +10 = 0x41200000; yaw rate +45 deg/s (counter-
  // clockwise) goes out as -45 = 0xC2340000; PWM 30000 = 0x7530.
  const Bytes rpyt{0x3C, 0x00, 0x00, 0xA0, 0x40, 0x00, 0x00, 0x20, 0x41, 0x00, 0x00, 0x34, 0xC2, 0x30, 0x75};
  // Armed first, on both ports while the vehicle's protocol version is unknown, then the thrust lock opened (three
  // times: one may be lost).
  EXPECT_EQ(out, (std::vector<Bytes>{test::kSupervisorArm, test::kPlatformArm, test::kUnlock, test::kUnlock, test::kUnlock, rpyt}));
  EXPECT_EQ(bridge.counters().commands, 1u);
  EXPECT_EQ(bridge.counters().unlocks, 1u);
}

TEST_F(Bridge, ArmingAndTheEmergencyStopGoToThePortOfTheVehiclesProtocol) {
  bridge.set_protocol_version(7);
  auto out = fly(kT0);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0], test::kPlatformArm) << "before protocol 12 cflib arms on the platform port";
  EXPECT_EQ(send(command(CommandKind::kEmergencyStop, kT0 + kMs), kT0 + kMs), std::vector<Bytes>{test::kLocalizationEmergencyStop});
  RadioBridge current{test::shipped(), test::kVehicle};
  current.set_protocol_version(12);
  out = wires(current.on_command(command(CommandKind::kFly, kT0), kT0));
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0], test::kSupervisorArm);
  EXPECT_EQ(wires(current.on_command(command(CommandKind::kEmergencyStop, kT0 + kMs), kT0 + kMs)), test::kEmergencyStops)
      << "the localization port's too: the first protocol-12 builds took only arming on the supervisor port";
}

TEST_F(Bridge, ASafeLevelAfterAStopOpensTheThrustLockButNeverArms) {
  bridge.set_protocol_version(7);
  (void)send(command(CommandKind::kStop, kT0), kT0);
  const auto out = send(command(CommandKind::kSafeLevel, kT0 + 10 * kMs, 0.29), kT0 + 10 * kMs);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0], test::kUnlock) << "a vehicle that disarmed itself on the ground is not armed by a safe level";
}

TEST_F(Bridge, YawRateGoesOutWithTheLegacySign) {
  (void)fly(kT0);
  const auto packets = bridge.on_command(command(CommandKind::kFly, kT0, 0.3, 0.0, 0.0, 0.5), kT0);
  ASSERT_EQ(packets.size(), 1u);
  const auto sp = crtp::decode<crtp::RpytSetpoint>(packets[0]);
  ASSERT_TRUE(sp.ok());
  EXPECT_FLOAT_EQ(sp->yaw_rate_dps, static_cast<float>(-0.5 * 180.0 / M_PI));
}

TEST_F(Bridge, UnlockPrecedesTheFirstSetpointAfterStartAndAfterEveryStop) {
  bridge.set_protocol_version(12);
  EXPECT_EQ(fly(kT0).size(), 5u);
  EXPECT_EQ(fly(kT0 + 10 * kMs).size(), 1u);
  EXPECT_EQ(send(command(CommandKind::kStop, kT0 + 20 * kMs), kT0 + 20 * kMs), std::vector<Bytes>{test::kStop});
  auto again = fly(kT0 + 30 * kMs);
  ASSERT_EQ(again.size(), 5u);
  EXPECT_EQ(again[1], test::kUnlock);
  EXPECT_EQ(again[3], test::kUnlock);
  EXPECT_EQ(send(command(CommandKind::kEmergencyStop, kT0 + 40 * kMs), kT0 + 40 * kMs), test::kEmergencyStops);
  EXPECT_EQ(fly(kT0 + 50 * kMs).size(), 5u);
  (void)bridge.on_pose(test::pose_at({0.0, 0.0, 0.02}, kT0 + 140 * kMs), kT0 + 140 * kMs);  // on the ground: no descent
  EXPECT_EQ(wires(bridge.tick(kT0 + 150 * kMs)), std::vector<Bytes>{test::kStop});
  EXPECT_EQ(fly(kT0 + 160 * kMs).size(), 5u) << "the watchdog's stop relocks too";
  EXPECT_EQ(bridge.counters().unlocks, 4u);
}

TEST_F(Bridge, SafeLevelIsLevelRpytAtTheCommandedThrust) {
  (void)fly(kT0);
  graph::ControlCommand safe = command(CommandKind::kSafeLevel, kT0 + 10 * kMs, 0.29, kNan, 0.3, kNan);
  const auto out = send(safe, kT0 + 10 * kMs);
  // PWM 45740 = 0xB2AC through the curve; angles and rate ignored (a NaN there does not block it).
  const Bytes level{0x3C, 0, 0, 0, 0, 0, 0, 0, 0x80, 0, 0, 0, 0, 0xAC, 0xB2};
  EXPECT_EQ(out, std::vector<Bytes>{level});
}

TEST_F(Bridge, StopAndEmergencyStopAreNeverRefused) {
  graph::ControlCommand estop = command(CommandKind::kEmergencyStop, kT0 - 60'000 * kMs, kNan, kNan, kNan, kNan);
  EXPECT_EQ(send(estop, kT0), test::kEmergencyStops) << "old and full of NaN: still sent";
  graph::ControlCommand stop = command(CommandKind::kStop, kT0 - 60'000 * kMs, kNan);
  EXPECT_EQ(send(stop, kT0), std::vector<Bytes>{test::kStop});
  graph::ControlCommand other = estop;
  other.vehicle_id = test::kVehicle + 1;
  EXPECT_TRUE(send(other, kT0).empty()) << "another vehicle's";
  EXPECT_EQ(bridge.counters().foreign, 1u);
}

TEST_F(Bridge, NonFiniteFlyCommandsAreRejectedAndCounted) {
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, kNan), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.3, kNan), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.3, 0.0, INFINITY), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.3, 0.0, 0.0, -INFINITY), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kSafeLevel, kT0, kNan), kT0).empty());
  EXPECT_EQ(bridge.counters().rejected_nonfinite, 5u);
  EXPECT_EQ(bridge.counters().commands, 0u);
  EXPECT_EQ(wires(bridge.tick(kT0)), std::vector<Bytes>{test::kStop}) << "a rejected command is not fresh";
}

graph::ClockOffset clock_of(std::string_view peer, std::int64_t offset_ns) {
  graph::ClockOffset o;
  o.service = std::string(graph::kRadioBridgeService);
  o.peer = std::string(peer);
  o.offset_ns = offset_ns;
  o.round_trip_ns = 200'000;
  return o;
}

TEST_F(Bridge, OutOfRangeUnknownAndStaleCommandsAreRejected) {
  bridge.on_clock(clock_of(graph::kControllerService, 0));
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.3, 0.61), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.3, 0.0, -0.61), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.3, 0.0, 0.0, 3.6), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, -0.01), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0, 0.49), kT0).empty());
  EXPECT_TRUE(send(command(static_cast<CommandKind>(7), kT0), kT0).empty());
  EXPECT_EQ(bridge.counters().rejected_range, 6u);
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0 - 101 * kMs), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0 + 101 * kMs), kT0).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, std::numeric_limits<std::int64_t>::min()), kT0).empty());
  EXPECT_EQ(bridge.counters().rejected_stale, 3u);
}

TEST_F(Bridge, ACommandsAgeIsJudgedOnThisClockThroughTheControllersOffset) {
  // Before the controller's clock is measured, a command's stamp says nothing of its age: it is flown (its arrival
  // starts the command timeout on this clock all the same).
  EXPECT_FALSE(send(command(CommandKind::kFly, kT0 + 300 * kMs), kT0).empty());
  // The controller's clock 300 ms ahead: its fresh commands carry stamps 300 ms ahead, and are flown; one made 150 ms
  // ago on its clock is refused.
  bridge.on_clock(clock_of(graph::kControllerService, 300 * kMs));
  EXPECT_FALSE(send(command(CommandKind::kFly, kT0 + 310 * kMs), kT0 + 10 * kMs).empty());
  EXPECT_TRUE(send(command(CommandKind::kFly, kT0 + 170 * kMs), kT0 + 20 * kMs).empty());
  EXPECT_EQ(bridge.counters().rejected_stale, 1u);
  // The latency from the mocap frame is taken on this clock too: the mocap bridge 2 s behind.
  bridge.on_clock(clock_of(graph::kMocapBridgeService, -2000 * kMs));
  auto c = command(CommandKind::kFly, kT0 + 330 * kMs);
  c.time.mocap_stamp_ns = kT0 - 1997 * kMs;  // 3 ms before it was sent, on this clock
  bridge.on_sent(c, kT0 + 6 * kMs);
  const auto status = bridge.link_status(kT0 + 40 * kMs, {}, "udp://127.0.0.1:19950");
  ASSERT_EQ(status.latency_us.size(), 1u);
  EXPECT_EQ(status.latency_us[0], 3000u);
}

TEST_F(Bridge, ThrustClampsAndFloorsAreCounted) {
  auto out = send(command(CommandKind::kFly, kT0, 0.45), kT0);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(Bytes(out[5].end() - 2, out[5].end()), (Bytes{0x60, 0xEA})) << "60000";
  out = send(command(CommandKind::kFly, kT0, 0.0326), kT0);
  EXPECT_EQ(Bytes(out[0].end() - 2, out[0].end()), (Bytes{0x10, 0x27})) << "the floor, 10000";
  out = send(command(CommandKind::kFly, kT0, 0.0), kT0);
  EXPECT_EQ(Bytes(out[0].end() - 2, out[0].end()), (Bytes{0x10, 0x27})) << "never below the floor in flight";
  EXPECT_EQ(bridge.counters().thrust_clamps, 1u);
  EXPECT_EQ(bridge.counters().thrust_floors, 2u);
}

TEST_F(Bridge, NoFreshCommandFor100MsGivesStopSetpointsEveryStopPeriod) {
  // No command yet: nothing for startup_grace_s (a restarted bridge may be under a flying vehicle), then stops.
  EXPECT_TRUE(bridge.tick(kT0 - 1000 * kMs).empty()) << "the first tick: the grace begins";
  EXPECT_TRUE(bridge.tick(kT0 - 601 * kMs).empty()) << "inside the 0.4 s grace";
  EXPECT_EQ(wires(bridge.tick(kT0 - 10 * kMs)), std::vector<Bytes>{test::kStop}) << "none yet, grace over";
  (void)fly(kT0);
  (void)bridge.on_pose(test::pose_at({0.0, 0.0, 0.02}, kT0 + 95 * kMs), kT0 + 95 * kMs);  // on the ground: no descent
  EXPECT_TRUE(bridge.tick(kT0 + 50 * kMs).empty());
  EXPECT_TRUE(bridge.tick(kT0 + 99 * kMs).empty());
  // The first at once, then one every stop_period_s (0.1 s), however often the bridge looks.
  for (std::int64_t t = 100; t <= 300; t += 10) {
    EXPECT_EQ(wires(bridge.tick(kT0 + t * kMs)), t % 100 == 0 ? std::vector<Bytes>{test::kStop} : std::vector<Bytes>{}) << t << " ms";
  }
  EXPECT_EQ(bridge.counters().stale_stops, 4u);
  (void)fly(kT0 + 310 * kMs);
  EXPECT_TRUE(bridge.tick(kT0 + 320 * kMs).empty());
}

TEST_F(Bridge, ARestartedBridgeTakesTheLinkBackWithoutStoppingAFlyingVehicle) {
  EXPECT_TRUE(bridge.tick(kT0).empty());
  EXPECT_TRUE(bridge.tick(kT0 + 200 * kMs).empty()) << "the controller not discovered yet";
  const auto out = fly(kT0 + 250 * kMs);
  ASSERT_EQ(out.size(), 6u) << "the arming and the unlock, then the setpoint";
  EXPECT_EQ(bridge.counters().stale_stops, 0u) << "never a stop";
}

TEST_F(Bridge, SameInputsGiveTheSameBytes) {
  RadioBridge other(test::shipped(), test::kVehicle);
  for (int k = 0; k < 200; ++k) {
    const std::int64_t t = kT0 + k * 7 * kMs;
    const auto kind = k % 50 == 49 ? CommandKind::kStop : CommandKind::kFly;
    const graph::ControlCommand c = command(kind, t, 0.3 + 0.001 * (k % 13), 0.01 * (k % 7), -0.02 * (k % 5), 0.1 * (k % 3));
    EXPECT_EQ(wires(bridge.on_command(c, t + kMs)), wires(other.on_command(c, t + kMs)));
    EXPECT_EQ(wires(bridge.tick(t + 3 * kMs)), wires(other.tick(t + 3 * kMs)));
  }
}

}  // namespace
}  // namespace pogo::radio_bridge
