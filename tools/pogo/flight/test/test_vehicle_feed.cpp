// The flying tools' view of a vehicle: from the emulator's truth, or from its state and its own telemetry.
#include <gtest/gtest.h>

#include "pogo/flight/fleet_vehicles.hpp"
#include "pogo/flight/vehicle_feed.hpp"

namespace pogo::flight {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

graph::RadioTelemetry telemetry(std::int64_t t_ns, std::uint16_t pwm, double vbat_v, graph::VehicleId v = 3) {
  graph::RadioTelemetry r;
  r.vehicle_id = v;
  r.stamp_ns = t_ns;
  r.motor_pwm = {pwm, pwm, pwm, pwm};
  r.vbat_v = vbat_v;
  r.has_vbat = r.has_power_state = r.has_motors = true;
  return r;
}

graph::VehicleState state(std::int64_t t_ns, graph::VehicleId v = 3) {
  graph::VehicleState s;
  s.vehicle_id = v;
  s.time.stamp_ns = t_ns;
  s.position_m = {0.1, 0.2, 0.3};
  s.velocity_mps = {0.0, 0.0, -0.5};
  s.validity = graph::StateValidity::kValid;
  return s;
}

TEST(VehicleFeed, TheVehicleSourceTakesPositionFromTheStateAndEnergyFromTheMotors) {
  const crazyflie::ThrustCurve curve;
  VehicleFeed f(3, Source::kVehicle, curve, model::RotorPowerParams{});
  f.on_telemetry(telemetry(kT0, 0, 4.1));
  auto s = f.on_state(state(kT0 + 5 * kMs));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->motors_off);
  EXPECT_EQ(s->r_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s->touchdowns, -1) << "not known without the truth";
  for (int k = 1; k <= 100; ++k) f.on_telemetry(telemetry(kT0 + k * 10 * kMs, 30000, 3.8));
  s = f.on_state(state(kT0 + 1005 * kMs));
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->motors_off);
  EXPECT_NEAR(s->energy.energy_sum_newton_s, 4.0 * curve.motor_thrust_n(30000) * 0.99, 1e-9) << "the first 10 ms had PWM 0";
  ASSERT_TRUE(s->telemetry_energy);
  EXPECT_EQ(f.battery().min_loaded_v, 3.8);
  EXPECT_EQ(f.battery().last_v, 3.8);
  EXPECT_EQ(f.battery().rest_v, 4.1) << "the last reading with the motors off";
  EXPECT_EQ(f.battery().readings, 101u);
  // Another vehicle, an invalid state, the other source's samples: nothing.
  f.on_telemetry(telemetry(kT0 + 2000 * kMs, 0, 3.0, 4));
  EXPECT_EQ(f.battery().last_v, 3.8);
  EXPECT_FALSE(f.on_state(state(kT0, 4)));
  graph::VehicleState lost = state(kT0 + 1100 * kMs);
  lost.validity = graph::StateValidity::kInvalid;
  EXPECT_FALSE(f.on_state(lost));
  EXPECT_FALSE(f.on_truth(graph::EmulatorTruth{}));
}

TEST(VehicleFeed, TheTruthSourceCarriesTheTelemetrysEnergyBesideItsOwn) {
  VehicleFeed f(3, Source::kTruth, crazyflie::ThrustCurve{}, model::RotorPowerParams{});
  graph::EmulatorTruth t;
  t.vehicle_id = 3;
  t.stamp_ns = kT0;
  t.rotor_force_n = {0.08, 0.08, 0.08, 0.08};
  t.energy_sum_newton_s = 1.5;
  t.energy_j = 12.0;
  t.touchdowns = 4;
  t.hard_stops = 1;
  auto s = f.on_truth(t);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->motors_off);
  EXPECT_EQ(s->energy.energy_sum_newton_s, 1.5);
  EXPECT_EQ(s->energy.energy_j, 12.0);
  EXPECT_EQ(s->touchdowns, 4);
  EXPECT_EQ(s->hard_stops, 1);
  EXPECT_FALSE(s->telemetry_energy) << "no telemetry yet";
  f.on_telemetry(telemetry(kT0, 20000, 4.0));
  f.on_telemetry(telemetry(kT0 + 10 * kMs, 20000, 4.0));
  s = f.on_truth(t);
  ASSERT_TRUE(s->telemetry_energy);
  EXPECT_GT(s->telemetry_energy->energy_sum_newton_s, 0.0);
  EXPECT_FALSE(f.on_state(state(kT0)));
}

}  // namespace
}  // namespace pogo::flight

namespace pogo::flight {
namespace {

TEST(FleetVehicles, ListsAndRanges) {
  EXPECT_EQ(parse_vehicle_list("all"), std::vector<int>{});
  EXPECT_EQ(parse_vehicle_list("3"), std::vector<int>{3});
  EXPECT_EQ(parse_vehicle_list("5-7,1,6"), (std::vector<int>{1, 5, 6, 7}));
  for (const char* bad : {"", "0", "1,,2", "x", "3-1", "1-", "65536", "2.5"}) {
    EXPECT_THROW(parse_vehicle_list(bad), std::invalid_argument) << bad;
  }
  try {
    parse_vehicle_list("1,b");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "vehicles '1,b': 'b' is not a vehicle id (1..65535)");
  }
}

}  // namespace
}  // namespace pogo::flight
