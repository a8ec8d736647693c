#pragma once
// Shared fixtures for the emulator tests: the shipped airframe, packet builders, a resting truth.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "pogo/config/param_file.hpp"
#include "pogo/crtp/codec.hpp"
#include "pogo/emulator/crazyflie.hpp"
#include "pogo/emulator/emulator_params.hpp"
#include "pogo/emulator/firmware_description.hpp"
#include "pogo/emulator/vehicle_sim.hpp"
#include "pogo/emulator/motor_thrust.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::emulator::test {

inline constexpr StampNs kMs = 1'000'000;
inline constexpr StampNs kS = 1'000'000'000;

inline std::filesystem::path deploy_dir() { return POGO_DEPLOY_DIR; }

/// The shipped Crazyflie 2.1 + pogo airframe, with or without its noise.
inline model::QuadParams airframe(bool noisy = false) {
  model::QuadParams p =
      sim::load_quad_study(config::ParamFile::load(deploy_dir() / "params" / "crazyflie21_pogo.yaml")).vehicle;
  if (!noisy) p.noise = model::NoiseParams{};
  return p;
}

/// The base PWM at which four motors carry the weight, from the thrust curve.
inline float hover_pwm(const model::QuadParams& p) {
  return static_cast<float>(std::round(motor_pwm_for(0.25 * p.mass_kg * p.gravity_mps2)));
}

/// A shipped firmware description (deploy/firmware/), loaded once per file.
inline std::shared_ptr<const FirmwareDescription> description(const std::string& file = "minimal.yaml") {
  static std::map<std::string, std::shared_ptr<const FirmwareDescription>> loaded;
  auto& d = loaded[file];
  if (!d) d = std::make_shared<const FirmwareDescription>(load_firmware_description(deploy_dir() / "firmware" / file));
  return d;
}

inline FirmwareConfig firmware(std::int32_t protocol_version = 7, bool auto_arm = true, const std::string& file = "minimal.yaml") {
  return FirmwareConfig{description(file), protocol_version, auto_arm};
}

/// A vehicle's configuration with the shipped minimal firmware.
inline VehicleConfig vehicle_config() {
  VehicleConfig c;
  c.firmware = firmware();
  return c;
}

/// What the accelerometer of a vehicle at rest, level, feels.
inline Eigen::Vector3d at_rest() { return Eigen::Vector3d(0.0, 0.0, 9.81); }

template <class M>
crtp::Packet packet(const M& message) {
  auto p = crtp::encode_uplink(crtp::Uplink{message});
  EXPECT_TRUE(p.ok());
  return p.ok() ? *p : crtp::Packet{};
}

inline crtp::Packet rpyt(float roll_deg, float pitch_deg, float yaw_rate_dps, float thrust) {
  return packet(crtp::RpytSetpoint{roll_deg, pitch_deg, yaw_rate_dps, thrust});
}

inline model::RigidState resting(double z_m = 0.5) {
  model::RigidState s;
  s.position_m.z() = z_m;
  return s;
}

inline double tilt_rad(const model::RigidState& s) {
  return std::acos(std::clamp((s.attitude * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

}  // namespace pogo::emulator::test
