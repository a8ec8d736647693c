// The emulated Crazyflie: packets in, motors out; supervisor, platform, replies, limits and bad input.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "emulator_test_support.hpp"
#include "pogo/emulator/crazyflie.hpp"

namespace pogo::emulator {
namespace {

using test::at_rest;
using test::kMs;
using test::kS;
using test::packet;
using test::resting;
using test::rpyt;

struct Flying {
  model::QuadParams vehicle = test::airframe();
  Crazyflie cf;
  StampNs now = 0;

  explicit Flying(std::int32_t protocol = 7, bool auto_arm = true)
      : cf(vehicle, AttitudeGains{}, 1, BatteryParams{}, 0, test::firmware(protocol, auto_arm)) {
    fly(0.0f);
    fly(40000.0f);
  }
  void fly(float thrust) { cf.receive(rpyt(0.0f, 0.0f, 0.0f, thrust), now); }
  const MotorOutput& tick() {
    const MotorOutput& m = cf.tick(now, resting(), at_rest());
    now += kMs;
    return m;
  }
  bool spinning() { return tick().force_n.sum() > 0.0; }
  /// Ticks to `until` with setpoints every 10 ms (or none), true when the motors ran at every tick.
  bool fly_until(StampNs until, bool send = true) {
    bool all = true;
    while (now < until) {
      if (send && now % (10 * kMs) == 0) fly(40000.0f);
      all = spinning() && all;
    }
    return all;
  }
};

template <class Reply>
Reply decoded_reply(const std::vector<crtp::Packet>& replies) {
  EXPECT_EQ(replies.size(), 1u);
  if (replies.size() != 1) return Reply{};
  auto down = crtp::decode_downlink(replies[0]);
  EXPECT_TRUE(down.ok());
  EXPECT_TRUE(down.ok() && std::holds_alternative<Reply>(*down));
  return down.ok() && std::holds_alternative<Reply>(*down) ? std::get<Reply>(*down) : Reply{};
}

TEST(Crazyflie, FliesTheSetpointThroughTheMotors) {
  Flying f;
  EXPECT_TRUE(f.spinning());
  for (auto pwm : f.cf.motors().pwm) EXPECT_EQ(pwm, 40000);
  EXPECT_EQ(f.cf.stats().setpoints, 2u);
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kReadyToFly);
  f.tick();
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kFlying);
}

TEST(Crazyflie, AttitudeControlRunsAt500Hz) {
  Flying f;
  f.cf.receive(rpyt(10.0f, 0.0f, 0.0f, 40000.0f), 0);
  model::RigidState s = resting();
  const MotorOutput first = f.cf.tick(0, s, at_rest());
  s.angular_velocity_radps.x() = 1.0;  // the rate changes, but the odd tick holds the torque
  const MotorOutput held = f.cf.tick(kMs, s, at_rest());
  const MotorOutput next = f.cf.tick(2 * kMs, s, at_rest());
  EXPECT_EQ(first.pwm, held.pwm);
  EXPECT_NE(next.pwm, held.pwm);
  EXPECT_GT(first.force_n[2] + first.force_n[3], first.force_n[0] + first.force_n[1]) << "rolls right side down";
}

TEST(Crazyflie, InFlightTheWatchdogLevelsAfter500msAndLocksAfter2sUntilAPowerCycle) {
  Flying f;
  ASSERT_TRUE(f.fly_until(100 * kMs));
  f.cf.receive(rpyt(10.0f, 0.0f, 0.0f, 40000.0f), f.now);  // the last setpoint, tilted
  const StampNs last = f.now;
  ASSERT_TRUE(f.fly_until(last + 501 * kMs, false));
  EXPECT_NE(f.cf.command().roll_rad, 0.0) << "500 ms old: still flown";
  f.tick();
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kWarningLevelOut);
  EXPECT_EQ(f.cf.command().roll_rad, 0.0) << "levelled";
  EXPECT_EQ(f.cf.command().thrust_pwm, 40000) << "thrust kept";
  ASSERT_TRUE(f.fly_until(last + 2000 * kMs, false));
  f.now = last + 2001 * kMs;
  EXPECT_FALSE(f.spinning());
  f.tick();
  EXPECT_TRUE(f.cf.supervisor().locked());
  // A new setpoint after the shut-off: the firmware stays locked until it is restarted.
  f.fly(0.0f);
  EXPECT_FALSE(f.fly_until(f.now + 500 * kMs));
  EXPECT_TRUE(f.cf.supervisor().locked());
  const auto bits = f.cf.supervisor().bitfield();
  EXPECT_TRUE(bits & crtp::supervisor_bit(crtp::SupervisorQuery::kIsLocked));
  EXPECT_FALSE(bits & crtp::supervisor_bit(crtp::SupervisorQuery::kCanFly));
}

TEST(Crazyflie, OnTheGroundASilentLinkLocksNothing) {
  Flying f;
  ASSERT_TRUE(f.fly_until(200 * kMs));
  // Motors off with setpoints going on until the supervisor no longer counts it as flying (2 s), as cflib's landings
  // do: the firmware locks a vehicle whose setpoints stop while it still counts as flying.
  for (const StampNs until = f.now + 2500 * kMs; f.now < until;) {
    if (f.now % (100 * kMs) == 0) f.fly(0.0f);
    EXPECT_FALSE(f.spinning());
  }
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kLanded);
  for (int k = 0; k < 5000; ++k) f.tick();  // then nothing for 5 s: ready again after landedTimeout, never locked
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kReadyToFly);
  f.fly(40000.0f);
  f.tick();
  EXPECT_TRUE(f.spinning()) << "it takes off on the next setpoint";
}

TEST(Crazyflie, SetpointsThatStopWithTheMotorsWhileItStillCountsAsFlyingLockIt) {
  Flying f;
  ASSERT_TRUE(f.fly_until(200 * kMs));
  f.fly(0.0f);  // motors off, and the link silent at once: flying (its 2 s hysteresis), so the watchdog locks it
  for (int k = 0; k < 2500; ++k) f.tick();
  EXPECT_TRUE(f.cf.supervisor().locked());
}

TEST(Crazyflie, StopSetpointsLandIt) {
  Flying f;
  ASSERT_TRUE(f.fly_until(200 * kMs));
  for (StampNs t = f.now; f.now < t + 6 * kS;) {
    if (f.now % (100 * kMs) == 0) f.cf.receive(packet(crtp::StopSetpoint{}), f.now);
    EXPECT_FALSE(f.spinning());
  }
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kReadyToFly) << "landed, and after landedTimeout ready again";
  EXPECT_FALSE(f.cf.supervisor().locked());
}

TEST(Crazyflie, EmergencyStopOnTheSupervisorPortIsLatched) {
  Flying f(12);
  EXPECT_TRUE(f.spinning());
  f.cf.receive(packet(crtp::EmergencyStop{}), f.now);
  EXPECT_FALSE(f.spinning());
  f.fly(0.0f);
  f.fly(40000.0f);
  EXPECT_FALSE(f.spinning());
  EXPECT_TRUE(decoded_reply<crtp::SupervisorRecoverReply>(f.cf.receive(packet(crtp::SupervisorRecover{}), f.now)).success)
      << "not crashed: a recovery succeeds, and does not unlock";
  EXPECT_FALSE(decoded_reply<crtp::SupervisorArmReply>(f.cf.receive(packet(crtp::SupervisorArm{true}), f.now)).success);
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(f.spinning());
  const auto info = decoded_reply<crtp::SupervisorInfoReply>(f.cf.receive(packet(crtp::SupervisorInfoRequest{}), f.now));
  EXPECT_TRUE(info.value & crtp::supervisor_bit(crtp::SupervisorQuery::kIsLocked));
  EXPECT_FALSE(info.value & crtp::supervisor_bit(crtp::SupervisorQuery::kCanFly));
}

TEST(Crazyflie, BeforeProtocol12TheSupervisorPortIsNotThereButTheLocalizationStopIs) {
  Flying f(7);
  const auto unsupported = f.cf.stats().unsupported;
  EXPECT_TRUE(f.cf.receive(packet(crtp::EmergencyStop{}), f.now).empty());
  EXPECT_TRUE(f.cf.receive(packet(crtp::SupervisorInfoRequest{}), f.now).empty());
  EXPECT_EQ(f.cf.stats().unsupported, unsupported + 2);
  EXPECT_TRUE(f.spinning()) << "an e-stop on a port this firmware has no handler for does nothing";
  f.cf.receive(packet(crtp::LocalizationEmergencyStop{}), f.now);
  EXPECT_FALSE(f.spinning());
  f.tick();
  EXPECT_TRUE(f.cf.supervisor().locked());
}

TEST(Crazyflie, EmergencyWatchdogMustBeKeptAlive) {
  Flying f;
  f.cf.receive(packet(crtp::LocalizationEmergencyStopWatchdog{}), f.now);
  const StampNs kicked = f.now;
  ASSERT_TRUE(f.fly_until(kicked + 300 * kMs));
  f.cf.receive(packet(crtp::LocalizationEmergencyStopWatchdog{}), f.now);
  const StampNs again = f.now;
  ASSERT_TRUE(f.fly_until(again + 1000 * kMs));
  f.fly_until(again + 1003 * kMs);
  EXPECT_TRUE(f.cf.supervisor().locked());
  EXPECT_FALSE(f.spinning());
}

TEST(Crazyflie, ArmingOnThePlatformPortAsCflibDoesBeforeProtocol12) {
  Flying f(7);
  // Disarming a stock (auto-arming) Crazyflie on the ground: it re-arms itself at once, as the firmware does.
  Flying ground(7);
  ground.fly(0.0f);
  for (int k = 0; k < 2100; ++k) ground.tick();
  const auto off = decoded_reply<crtp::PlatformArmReply>(ground.cf.receive(packet(crtp::PlatformArmRequest{false}), ground.now));
  EXPECT_TRUE(off.success);
  EXPECT_FALSE(off.is_armed.has_value()) << "the firmware's reply is [1, success]";
  for (int k = 0; k < 5; ++k) ground.tick();
  EXPECT_TRUE(ground.cf.supervisor().armed());
  // Disarming in flight: the firmware locks the vehicle, motors off.
  ASSERT_TRUE(f.fly_until(100 * kMs));
  EXPECT_TRUE(decoded_reply<crtp::PlatformArmReply>(f.cf.receive(packet(crtp::PlatformArmRequest{false}), f.now)).success);
  f.tick();
  f.tick();
  EXPECT_TRUE(f.cf.supervisor().locked());
  EXPECT_FALSE(f.fly_until(f.now + 100 * kMs));
  EXPECT_FALSE(decoded_reply<crtp::PlatformArmReply>(f.cf.receive(packet(crtp::PlatformArmRequest{true}), f.now)).success);
}

TEST(Crazyflie, AVehicleThatRequiresArmingFliesOnlyOnceArmed) {
  for (const std::int32_t protocol : {7, 12}) {
    Flying f(protocol, false);
    EXPECT_FALSE(f.spinning()) << "not armed";
    EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kPreFlChecksPassed);
    if (protocol == 12) {
      const auto on = decoded_reply<crtp::SupervisorArmReply>(f.cf.receive(packet(crtp::SupervisorArm{true}), f.now));
      EXPECT_TRUE(on.success && on.is_armed);
    } else {
      EXPECT_TRUE(decoded_reply<crtp::PlatformArmReply>(f.cf.receive(packet(crtp::PlatformArmRequest{true}), f.now)).success);
    }
    f.tick();
    EXPECT_TRUE(f.spinning()) << "protocol " << protocol;
    EXPECT_FALSE(f.cf.supervisor().bitfield() & crtp::supervisor_bit(crtp::SupervisorQuery::kIsAutoArmed));
  }
}

TEST(Crazyflie, TumbledVehicleIsCrashedUntilRecoveredUpright) {
  Flying f;
  model::RigidState tilted = resting();
  tilted.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()));
  for (int k = 0; k < 1100; ++k, f.now += kMs) {
    if (k % 10 == 0) f.fly(40000.0f);
    f.cf.tick(f.now, tilted, at_rest());
  }
  EXPECT_TRUE(f.cf.supervisor().crashed());
  EXPECT_EQ(f.cf.supervisor().state(), SupervisorState::kCrashed);
  EXPECT_EQ(f.cf.motors().force_n.sum(), 0.0);
  EXPECT_FALSE(decoded_reply<crtp::PlatformRecoverReply>(f.cf.receive(packet(crtp::PlatformRecoverRequest{}), f.now)).success);
  f.tick();
  EXPECT_TRUE(decoded_reply<crtp::PlatformRecoverReply>(f.cf.receive(packet(crtp::PlatformRecoverRequest{}), f.now)).success);
  for (int k = 0; k < 5; ++k) f.tick();
  EXPECT_FALSE(f.cf.supervisor().crashed());
  EXPECT_TRUE(f.cf.supervisor().motors_allowed()) << supervisor_state_name(f.cf.supervisor().state());
  f.fly_until(f.now + 20 * kMs);
  EXPECT_TRUE(f.spinning());
}

TEST(Crazyflie, AnUpsideDownVehicleTumblesWithin100ms) {
  Flying f;
  model::RigidState upside = resting();
  upside.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitX()));
  for (int k = 0; k < 102; ++k, f.now += kMs) f.cf.tick(f.now, upside, -at_rest());
  EXPECT_TRUE(f.cf.supervisor().tumbled());
}

TEST(Crazyflie, AnswersStateQueriesEchoesAndVersions) {
  Flying f(12);
  f.tick();
  f.tick();  // the motors ran a tick ago: flying
  const auto info = decoded_reply<crtp::SupervisorInfoReply>(f.cf.receive(packet(crtp::SupervisorInfoRequest{}), f.now));
  using Q = crtp::SupervisorQuery;
  for (Q q : {Q::kIsArmed, Q::kIsAutoArmed, Q::kCanFly, Q::kIsFlying}) {
    EXPECT_TRUE(info.value & crtp::supervisor_bit(q)) << static_cast<int>(q);
  }
  EXPECT_FALSE(info.value & crtp::supervisor_bit(Q::kCanBeArmed)) << "armed already: only PreFlChecksPassed can arm";
  const auto one = decoded_reply<crtp::SupervisorInfoReply>(f.cf.receive(packet(crtp::SupervisorInfoRequest{Q::kIsLocked}), f.now));
  EXPECT_EQ(one.query, Q::kIsLocked);
  EXPECT_EQ(one.value, 0);
  const crtp::LinkEcho echo{{1, 2, 3}};
  EXPECT_EQ(decoded_reply<crtp::LinkEcho>(f.cf.receive(packet(echo), f.now)), echo);
  EXPECT_TRUE(f.cf.receive(crtp::null_packet(), f.now).empty()) << "the firmware never answers a null packet";
  EXPECT_EQ(decoded_reply<crtp::ProtocolVersionReply>(f.cf.receive(packet(crtp::ProtocolVersionRequest{}), f.now)).version, 12);
  EXPECT_EQ(decoded_reply<crtp::DeviceTypeReply>(f.cf.receive(packet(crtp::DeviceTypeRequest{}), f.now)).text, "Crazyflie 2.1");
  EXPECT_LE(decoded_reply<crtp::FirmwareVersionReply>(f.cf.receive(packet(crtp::FirmwareVersionRequest{}), f.now)).text.size(), 29u);
  EXPECT_EQ(decoded_reply<crtp::LinkSourceReply>(f.cf.receive(packet(crtp::LinkSourceRequest{}), f.now)).text, "Bitcraze Crazyflie");
  Flying seven(7);
  EXPECT_EQ(decoded_reply<crtp::ProtocolVersionReply>(seven.cf.receive(packet(crtp::ProtocolVersionRequest{}), 0)).version, 7);
  EXPECT_EQ(decoded_reply<crtp::PlatformContinuousWave>(seven.cf.receive(packet(crtp::PlatformContinuousWave{false}), 0)).enable, false);
  const auto note = seven.cf.receive(packet(crtp::PlatformUserNotification{true}), 0);
  ASSERT_EQ(note.size(), 1u);
  EXPECT_TRUE(note[0].payload.empty()) << "an empty packet";
}

TEST(Crazyflie, StabilizerStopIsAnEmergencyStop) {
  Flying f;
  const crtp::TocItem* stop = f.cf.params().toc().find("stabilizer.stop");
  ASSERT_NE(stop, nullptr);
  f.cf.receive(packet(crtp::ParamWriteRequest{stop->id, {1}}), f.now);
  f.tick();
  f.tick();
  EXPECT_TRUE(f.cf.supervisor().locked());
  f.cf.receive(packet(crtp::ParamWriteRequest{stop->id, {0}}), f.now);
  EXPECT_FALSE(f.fly_until(f.now + 50 * kMs)) << "latched until the next boot";
}

TEST(Crazyflie, MotorLimitsHoldAtFullThrustAndFullTilt) {
  Flying f;
  crtp::Packet full = rpyt(80.0f, -80.0f, 1500.0f, 60000.0f);
  full.payload[12] = full.payload[13] = 0xFF;  // thrust 65535: the wire allows it, the encoder does not
  f.cf.receive(full, f.now);
  for (int k = 0; k < 10; ++k) {
    const MotorOutput& m = f.tick();
    EXPECT_TRUE((m.force_n.array() >= 0.0).all() && (m.force_n.array() <= f.vehicle.rotor_force_max_n).all());
    for (auto pwm : m.pwm) EXPECT_LE(pwm, 65535);
  }
  EXPECT_EQ(f.cf.command().thrust_pwm, 60000);
}

TEST(Crazyflie, ExternalPosesAndUnsupportedSetpointsAreCounted) {
  Flying f;
  f.cf.receive(packet(crtp::ExternalPose{{0.1f, 0.2f, 0.3f}, {0.0f, 0.0f, 0.0f, 1.0f}}), f.now);
  f.cf.receive(packet(crtp::ExternalPosition{{0.1f, 0.2f, 0.3f}}), f.now);
  f.cf.receive(packet(crtp::PositionSetpoint{0.0f, 0.0f, 1.0f, 0.0f}), f.now);
  f.cf.receive(packet(crtp::HoverSetpoint{}), f.now);
  EXPECT_EQ(f.cf.stats().external_poses, 2u);
  EXPECT_EQ(f.cf.stats().unsupported, 2u);
  EXPECT_TRUE(f.spinning()) << "the RPYT setpoint still flies";
}

TEST(Crazyflie, BadPacketsAreCountedNeverCrash) {
  Flying f(12);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 40);
  for (int k = 0; k < 20000; ++k) {
    crtp::Packet p;
    p.port = static_cast<std::uint8_t>(byte(rng) & 0x1F);  // some beyond port 15
    p.channel = static_cast<std::uint8_t>(byte(rng) & 0x07);
    p.payload.resize(static_cast<std::size_t>(length(rng)));
    for (auto& b : p.payload) b = static_cast<std::uint8_t>(byte(rng));
    f.cf.receive(p, f.now);
    if (k % 10 == 0) f.tick();
  }
  const CrazyflieStats& s = f.cf.stats();
  EXPECT_EQ(s.packets, 20002u);
  EXPECT_GT(s.decode_errors, 10000u);
  EXPECT_EQ(s.packets, s.decode_errors + s.rejected + s.setpoints + s.stops + s.notify_stops + s.unsupported +
                           s.external_poses + s.supervisor + s.link + s.telemetry);
  const auto before = f.cf.stats().rejected;
  crtp::Packet nan_roll = rpyt(0.0f, 0.0f, 0.0f, 1000.0f);
  const float nan = NAN;
  std::memcpy(nan_roll.payload.data(), &nan, sizeof nan);
  f.cf.receive(nan_roll, f.now);
  f.cf.receive(rpyt(89.5f, 0.0f, 0.0f, 1000.0f), f.now);
  crtp::Packet steep = rpyt(0.0f, 0.0f, 0.0f, 1000.0f);
  const float ninety_five = 95.0f;
  std::memcpy(steep.payload.data(), &ninety_five, sizeof ninety_five);
  f.cf.receive(steep, f.now);
  EXPECT_EQ(f.cf.stats().rejected, before + 1) << "the wire roll of 95 deg";
}

}  // namespace
}  // namespace pogo::emulator
