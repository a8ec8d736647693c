#pragma once
// Shared by the radio-bridge tests: the shipped parameters, commands, and packets as wire bytes.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "pogo/config/param_file.hpp"
#include "pogo/crtp/packet.hpp"
#include "pogo/radio_bridge/params.hpp"
#include "pogo/radio_bridge/radio_bridge.hpp"

namespace pogo::radio_bridge::test {

using Bytes = std::vector<std::uint8_t>;

inline constexpr graph::VehicleId kVehicle = 3;
inline constexpr std::int64_t kMs = 1'000'000;
inline constexpr std::int64_t kT0 = 1'700'000'000'000'000'000LL;

inline Params shipped() { return load_params(config::ParamFile::load(POGO_DEPLOY_DIR "/radio_bridge.yaml")); }

inline graph::ControlCommand command(graph::CommandKind kind, std::int64_t stamp_ns, double thrust_n = 0.3, double roll_rad = 0.0,
                              double pitch_rad = 0.0, double yaw_rate_radps = 0.0) {
  graph::ControlCommand c;
  c.vehicle_id = kVehicle;
  c.time.stamp_ns = stamp_ns;
  c.kind = kind;
  c.thrust_n = thrust_n;
  c.roll_rad = roll_rad;
  c.pitch_rad = pitch_rad;
  c.yaw_rate_radps = yaw_rate_radps;
  return c;
}

/// A tracked pose of the test vehicle.
inline graph::MocapPose pose_at(const Eigen::Vector3d& position_m, std::int64_t stamp_ns) {
  graph::MocapPose p;
  p.vehicle_id = kVehicle;
  p.time.stamp_ns = stamp_ns;
  p.position_m = position_m;
  p.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  p.tracking_valid = true;
  return p;
}

inline Bytes wire(const crtp::Packet& p) {
  auto bytes = crtp::serialize(p);
  EXPECT_TRUE(bytes.ok());
  return bytes.ok() ? *bytes : Bytes{};
}

inline std::vector<Bytes> wires(const std::vector<crtp::Packet>& packets) {
  std::vector<Bytes> out;
  for (const auto& p : packets) out.push_back(wire(p));
  return out;
}

/// Header 0x3C, then <fffH; the pitch field carries -pitch, so a zero pitch goes out as -0.0f (as cflib's).
inline const Bytes kUnlock{0x3C, 0, 0, 0, 0, 0, 0, 0, 0x80, 0, 0, 0, 0, 0, 0};
inline const Bytes kStop{0x7C, 0x00};
inline const Bytes kEmergencyStop{0x9D, 0x03};
inline const Bytes kLocalizationEmergencyStop{0x6D, 0x03};
inline const Bytes kSupervisorArm{0x9D, 0x01, 0x01};
inline const Bytes kPlatformArm{0xDC, 0x01, 0x01};
/// What a vehicle whose protocol version is not known yet gets: the command on both ports.
inline const std::vector<Bytes> kEmergencyStops{kEmergencyStop, kLocalizationEmergencyStop};

}  // namespace pogo::radio_bridge::test
