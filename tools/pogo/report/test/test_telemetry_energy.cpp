// Energy from the vehicle's own motor PWM: the meters' arithmetic, gaps, and agreement with the emulator's truth.
#include <gtest/gtest.h>

#include <filesystem>

#include "pogo/config/param_file.hpp"
#include "pogo/emulator/motor_thrust.hpp"
#include "pogo/emulator/vehicle_sim.hpp"
#include "pogo/model/rotor_power.hpp"
#include "pogo/report/telemetry_energy.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::report {
namespace {

constexpr std::int64_t kMs = 1'000'000;

graph::RadioTelemetry at(std::int64_t stamp_ns, std::uint16_t pwm) {
  graph::RadioTelemetry t;
  t.vehicle_id = 1;
  t.stamp_ns = stamp_ns;
  t.motor_pwm = {pwm, pwm, pwm, pwm};
  t.has_motors = true;
  return t;
}

TEST(TelemetryEnergy, HoldsEachSamplesPwmUntilTheNext) {
  const crazyflie::ThrustCurve curve;
  model::RotorPowerParams power;
  TelemetryEnergy e(curve, power);
  for (int k = 0; k <= 100; ++k) e.add(at(k * 10 * kMs, 30000));
  const EnergyReading r = e.reading();
  const double f = curve.motor_thrust_n(30000);
  EXPECT_NEAR(r.t_s, 1.0, 1e-12);
  EXPECT_NEAR(r.energy_sum_newton_s, 4.0 * f * 1.0, 1e-12);
  EXPECT_NEAR(r.energy_norm_newton_s, 2.0 * f * 1.0, 1e-12) << "four equal forces: |f| = 2 f";
  EXPECT_NEAR(r.energy_j, model::vehicle_power_w(power, Eigen::Vector4d::Constant(f)) * 1.0, 1e-9);
}

TEST(TelemetryEnergy, GapsAndOldSamplesAreNotIntegrated) {
  TelemetryEnergy e(crazyflie::ThrustCurve{}, model::RotorPowerParams{});
  e.add(at(0, 30000));
  e.add(at(10 * kMs, 30000));
  e.add(at(510 * kMs, 30000));  // 0.5 s without a sample: the link was lost
  e.add(at(500 * kMs, 30000));  // older than the newest
  EXPECT_EQ(e.gaps(), 1u);
  EXPECT_EQ(e.out_of_order(), 1u);
  EXPECT_NEAR(e.reading().energy_sum_newton_s, 4.0 * crazyflie::ThrustCurve{}.motor_thrust_n(30000) * 0.01, 1e-12);
  EXPECT_THROW(TelemetryEnergy(crazyflie::ThrustCurve{}, model::RotorPowerParams{}, 0.0), std::invalid_argument);
  graph::RadioTelemetry none = at(600 * kMs, 30000);
  none.has_motors = false;  // a firmware that logs no motor.*: its zeros are no reading
  e.add(none);
  EXPECT_EQ(e.without_motors(), 1u);
  EXPECT_NEAR(e.reading().energy_sum_newton_s, 4.0 * crazyflie::ThrustCurve{}.motor_thrust_n(30000) * 0.01, 1e-12);
}

TEST(TelemetryEnergy, AgreesWithTheEmulatorsTruthWithinOnePercent) {
  // The emulated vehicle hovering under the firmware's attitude loop; the telemetry's PWM sampled every 10 ms (its
  // 100 Hz motors block) against the truth's meters integrated every 1 ms over the plant's forces. The motors move
  // between samples (the attitude loop at 500 Hz), so the two differ by the sampling: 1 % is the bound this test
  // holds them to over 3 s.
  model::QuadParams vehicle = sim::load_quad_study(config::ParamFile::load(std::filesystem::path(POGO_DEPLOY_DIR) /
                                                                           "params" / "crazyflie21_pogo.yaml")).vehicle;
  emulator::VehicleConfig config;
  config.firmware.description = std::make_shared<const emulator::FirmwareDescription>(
      emulator::load_firmware_description(std::filesystem::path(POGO_DEPLOY_DIR) / "firmware" / "minimal.yaml"));
  config.start_m = {0.0, 0.0, 0.5};
  config.stand.enabled = false;
  emulator::VehicleSim sim(config, vehicle, 0);
  const auto rpyt = [](float thrust) { return *crtp::encode(crtp::RpytSetpoint{0.0f, 0.0f, 0.0f, thrust}); };
  sim.receive(rpyt(0.0f), 0);
  const float hover = static_cast<float>(std::round(emulator::motor_pwm_for(0.25 * vehicle.mass_kg * vehicle.gravity_mps2)));
  TelemetryEnergy e(crazyflie::ThrustCurve{}, vehicle.power);
  double truth_sum_start = 0.0, truth_j_start = 0.0;
  for (std::int64_t t = 0; t <= 3000 * kMs; t += kMs) {
    if (t % (50 * kMs) == 0) sim.receive(rpyt(hover), t);
    sim.advance_to(t);
    if (t % (10 * kMs) == 0) {
      graph::RadioTelemetry s;
      s.vehicle_id = 1;
      s.stamp_ns = t;
      for (std::size_t i = 0; i < 4; ++i) s.motor_pwm[i] = sim.crazyflie().motors().pwm[i];
      s.has_motors = true;
      e.add(s);
      if (t == 0) {
        truth_sum_start = sim.truth().energy_sum_newton_s;
        truth_j_start = sim.truth().energy_j;
      }
    }
  }
  const double truth_sum = sim.truth().energy_sum_newton_s - truth_sum_start;
  const double truth_j = sim.truth().energy_j - truth_j_start;
  ASSERT_GT(truth_sum, 0.9) << "it flew: about its weight, 0.32 N, for 3 s";
  EXPECT_NEAR(e.reading().energy_sum_newton_s, truth_sum, 0.01 * truth_sum);
  EXPECT_NEAR(e.reading().energy_j, truth_j, 0.01 * truth_j);
}

}  // namespace
}  // namespace pogo::report
