#include "pogo/emulator/firmware_toc.hpp"

#include <cmath>
#include <map>

namespace pogo::emulator {
namespace {

double flag(bool b) { return b ? 1.0 : 0.0; }

const std::map<std::string, LogReader>& readers() {
  static const std::map<std::string, LogReader> table{
      {"pm.vbat", [](const OnboardState& s) { return s.vbat_v; }},
      {"pm.vbatMV", [](const OnboardState& s) { return std::round(s.vbat_v * 1000.0); }},
      {"pm.state", [](const OnboardState& s) { return static_cast<double>(s.pm_state); }},
      {"pm.batteryLevel", [](const OnboardState& s) { return static_cast<double>(s.battery_level); }},
      {"motor.m1", [](const OnboardState& s) { return s.motor_pwm[0]; }},
      {"motor.m2", [](const OnboardState& s) { return s.motor_pwm[1]; }},
      {"motor.m3", [](const OnboardState& s) { return s.motor_pwm[2]; }},
      {"motor.m4", [](const OnboardState& s) { return s.motor_pwm[3]; }},
      {"motor.m1req", [](const OnboardState& s) { return s.motor_pwm[0]; }},
      {"motor.m2req", [](const OnboardState& s) { return s.motor_pwm[1]; }},
      {"motor.m3req", [](const OnboardState& s) { return s.motor_pwm[2]; }},
      {"motor.m4req", [](const OnboardState& s) { return s.motor_pwm[3]; }},
      {"stabilizer.roll", [](const OnboardState& s) { return s.roll_deg; }},
      {"stabilizer.pitch", [](const OnboardState& s) { return s.pitch_deg; }},
      {"stabilizer.yaw", [](const OnboardState& s) { return s.yaw_deg; }},
      {"stabilizer.thrust", [](const OnboardState& s) { return s.thrust; }},
      {"controller.cmd_thrust", [](const OnboardState& s) { return s.thrust; }},
      {"sys.canfly", [](const OnboardState& s) { return flag(s.can_fly); }},
      {"sys.isFlying", [](const OnboardState& s) { return flag(s.is_flying); }},
      {"sys.isTumbled", [](const OnboardState& s) { return flag(s.is_tumbled); }},
      {"supervisor.info", [](const OnboardState& s) { return static_cast<double>(s.supervisor_info); }},
      {"stateEstimate.x", [](const OnboardState& s) { return s.position_m[0]; }},
      {"stateEstimate.y", [](const OnboardState& s) { return s.position_m[1]; }},
      {"stateEstimate.z", [](const OnboardState& s) { return s.position_m[2]; }},
      {"stateEstimate.vx", [](const OnboardState& s) { return s.velocity_mps[0]; }},
      {"stateEstimate.vy", [](const OnboardState& s) { return s.velocity_mps[1]; }},
      {"stateEstimate.vz", [](const OnboardState& s) { return s.velocity_mps[2]; }},
      {"stateEstimate.roll", [](const OnboardState& s) { return s.roll_deg; }},
      {"stateEstimate.pitch", [](const OnboardState& s) { return s.pitch_deg; }},
      {"stateEstimate.yaw", [](const OnboardState& s) { return s.yaw_deg; }},
      {"stateEstimate.qx", [](const OnboardState& s) { return s.quaternion_xyzw[0]; }},
      {"stateEstimate.qy", [](const OnboardState& s) { return s.quaternion_xyzw[1]; }},
      {"stateEstimate.qz", [](const OnboardState& s) { return s.quaternion_xyzw[2]; }},
      {"stateEstimate.qw", [](const OnboardState& s) { return s.quaternion_xyzw[3]; }},
      {"gyro.x", [](const OnboardState& s) { return s.rate_dps[0]; }},
      {"gyro.y", [](const OnboardState& s) { return s.rate_dps[1]; }},
      {"gyro.z", [](const OnboardState& s) { return s.rate_dps[2]; }},
      {"acc.x", [](const OnboardState& s) { return s.acc_g[0]; }},
      {"acc.y", [](const OnboardState& s) { return s.acc_g[1]; }},
      {"acc.z", [](const OnboardState& s) { return s.acc_g[2]; }},
      {"memTst.errCntW", [](const OnboardState& s) { return s.tester_write_errors; }},
  };
  return table;
}

double reads_zero(const OnboardState&) { return 0.0; }

}  // namespace

LogReader simulated_log_reader(const std::string& full_name) {
  const auto it = readers().find(full_name);
  return it == readers().end() ? nullptr : it->second;
}

std::vector<LogVariableDef> firmware_log_variables(const FirmwareDescription& firmware) {
  std::vector<LogVariableDef> out;
  out.reserve(firmware.log.size());
  for (const FirmwareLogItem& v : firmware.log) {
    const LogReader r = simulated_log_reader(v.full_name());
    out.push_back({v.group, v.name, v.type, r != nullptr ? r : &reads_zero});
  }
  return out;
}

std::vector<ParamDef> firmware_params(const FirmwareDescription& firmware) {
  std::vector<ParamDef> out;
  out.reserve(firmware.params.size());
  for (const FirmwareParamItem& p : firmware.params) out.push_back({p.group, p.name, p.type, p.value, p.read_only, p.core, p.persistent});
  return out;
}

}  // namespace pogo::emulator
