#include "pogo/emulator/crazyflie.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "pogo/crtp/codec.hpp"
#include "pogo/emulator/firmware_toc.hpp"
#include "pogo/model/rotor_power.hpp"

namespace pogo::emulator {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

void reply(std::vector<crtp::Packet>& out, const crtp::Downlink& message) {
  // Encoding a reply built here cannot fail; if it ever did, no reply is what the host would see.
  if (auto packet = crtp::encode_downlink(message)) out.push_back(std::move(*packet));
}

// The supervisor port's messages: answered from protocol version 12 on, dropped before it.
template <class T>
constexpr bool kOnSupervisorPort = T::kRoute.port == crtp::Port::kSupervisor;

template <class T>
constexpr bool kParamMiscV2 = std::is_same_v<T, crtp::ParamGetExtendedTypeV2> || std::is_same_v<T, crtp::ParamGetDefaultValueV2>;

// The emulator's battery thresholds (battery: in its parameters) as a lab's vehicle holds its own: stored values of the
// persistent pm params, over the firmware's defaults, unless the vehicle has stored others itself.
StoredParams with_battery_thresholds(StoredParams stored, const FirmwareDescription& firmware, const BatteryParams& battery) {
  for (const auto& p : firmware.params) {
    const std::string name = p.full_name();
    const double v = name == "pm.lowVoltage" ? battery.low_voltage_v : name == "pm.criticalLowVoltage" ? battery.critical_voltage_v : p.value;
    if (v == p.value || stored.count(name) != 0) continue;
    if (auto bytes = crtp::encode_var(p.type, v, name)) stored[name] = *bytes;
  }
  return stored;
}

// At most 29 characters, as the firmware's version reply carries.
constexpr const char* kFirmwareVersion = "2024.2+pogo-emulator";
constexpr const char* kDeviceType = "Crazyflie 2.1";
constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

void FirmwareConfig::validate() const {
  if (!description) throw std::invalid_argument("firmware.description_file: no firmware description");
  if (protocol_version != 7 && protocol_version != 12) {
    throw std::invalid_argument("firmware.protocol_version must be 7 (arming on the platform port) or 12 (the supervisor port too)");
  }
}

Crazyflie::Crazyflie(const model::QuadParams& vehicle, const AttitudeGains& gains, std::uint64_t seed, const BatteryParams& battery,
                     StampNs boot_ns, const FirmwareConfig& firmware, NonVolatile non_volatile)
    : firmware_((firmware.validate(), firmware)),
      supervisor_(firmware.auto_arm, boot_ns),
      attitude_(gains, vehicle, seed),
      power_(vehicle),
      power_model_(vehicle.power),
      battery_(battery),
      log_(firmware_log_variables(*firmware.description)),
      params_(firmware_params(*firmware.description), with_battery_thresholds(std::move(non_volatile.params), *firmware.description, battery)),
      memory_(std::move(non_volatile.eeprom)),
      accelerometer_(vehicle.gravity_mps2),
      boot_ns_(boot_ns) {
  apply_params();  // stored values act from boot
}

std::vector<crtp::Packet> Crazyflie::take_downlink() {
  std::vector<crtp::Packet> out;
  out.swap(downlink_);
  return out;
}

void Crazyflie::apply_params() {
  // The firmware takes whatever is written; a value the emulator cannot act on (NaN, or beyond what its variable holds,
  // for a description that gives these params another type) leaves the last one.
  const auto finite = [](std::optional<double> v) { return v && std::isfinite(*v) ? v : std::nullopt; };
  const auto within = [&](std::optional<double> v, double hi) { return finite(v) && *v >= 0.0 && *v <= hi ? v : std::nullopt; };
  stop_param_ = params_.value("stabilizer.stop").value_or(0.0) != 0.0;  // NaN is non-zero: a stop, as the firmware's test
  // The firmware forces the idle thrust to 0 unless the build requires arming, and truncates it to the motors' 16 bits.
  if (const auto idle = within(params_.value("powerDist.idleThrust"), 4294967295.0)) {
    idle_pwm_ = firmware_.auto_arm ? 0u : static_cast<std::uint32_t>(*idle) & 0xFFFFu;
  }
  if (const auto t = within(params_.value("supervisor.landedTimeout"), 65535.0)) landed_timeout_ns_ = static_cast<StampNs>(*t) * 1'000'000;
  if (const auto v = finite(params_.value("pm.lowVoltage"))) battery_.params().low_voltage_v = *v;
  if (const auto v = finite(params_.value("pm.criticalLowVoltage"))) battery_.params().critical_voltage_v = *v;
  if (params_.value("memTst.resetW").value_or(0.0) != 0.0) {
    memory_.reset_tester_errors();
    (void)params_.set_from_vehicle("memTst.resetW", 0.0);  // a trigger: the firmware clears it without telling
  }
}

OnboardState Crazyflie::onboard_state() const {
  OnboardState s;
  s.vbat_v = battery_.terminal_v();
  s.pm_state = static_cast<int>(battery_.state());
  s.battery_level = battery_.battery_level();
  for (std::size_t i = 0; i < 4; ++i) s.motor_pwm[i] = motors_.pwm[i];
  const Eigen::Vector3d rpy = euler_zyx(truth_.attitude) * kRadToDeg;
  s.roll_deg = rpy.x();
  s.pitch_deg = -rpy.y();  // the firmware's state.attitude.pitch is the legacy, inverted one
  s.yaw_deg = rpy.z();
  s.thrust = command_.thrust_pwm;
  s.can_fly = !battery_.shut_down() && supervisor_.motors_allowed();
  s.is_flying = supervisor_.flying();
  s.is_tumbled = supervisor_.tumbled();
  s.supervisor_info = supervisor_.bitfield();
  for (int i = 0; i < 3; ++i) {
    s.position_m[static_cast<std::size_t>(i)] = truth_.position_m[i];
    s.velocity_mps[static_cast<std::size_t>(i)] = truth_.velocity_mps[i];
    s.rate_dps[static_cast<std::size_t>(i)] = truth_.angular_velocity_radps[i] * kRadToDeg;
    s.acc_g[static_cast<std::size_t>(i)] = accelerometer_.reading_g()[i];
  }
  s.quaternion_xyzw = {truth_.attitude.x(), truth_.attitude.y(), truth_.attitude.z(), truth_.attitude.w()};
  s.tester_write_errors = memory_.tester_write_errors();
  return s;
}

std::vector<crtp::Packet> Crazyflie::receive(const crtp::Packet& packet, StampNs t_ns) {
  ++stats_.packets;
  std::vector<crtp::Packet> out;
  auto decoded = crtp::decode_uplink(packet);
  if (!decoded) {
    ++stats_.decode_errors;
    return out;
  }
  std::visit(
      Overloaded{
          [&](const crtp::RpytSetpoint& m) { ++(commander_.rpyt(m, t_ns) ? stats_.setpoints : stats_.rejected); },
          [&](const crtp::StopSetpoint&) {
            commander_.stop(t_ns);
            ++stats_.stops;
          },
          [&](const crtp::NotifySetpointStop&) {
            commander_.notify_stop();
            ++stats_.notify_stops;
          },
          [&](const crtp::VelocityWorldSetpoint&) { ++stats_.unsupported; },
          [&](const crtp::ZDistanceSetpoint&) { ++stats_.unsupported; },
          [&](const crtp::HoverSetpoint&) { ++stats_.unsupported; },
          [&](const crtp::FullStateSetpoint&) { ++stats_.unsupported; },
          [&](const crtp::PositionSetpoint&) { ++stats_.unsupported; },
          [&](const crtp::ExternalPosition&) { ++stats_.external_poses; },
          [&](const crtp::ExternalPose&) { ++stats_.external_poses; },
          [&](const crtp::PackedPose&) { ++stats_.external_poses; },
          [&](const crtp::PackedPosition&) { ++stats_.external_poses; },
          [&](const crtp::LocalizationEmergencyStop&) {
            supervisor_.emergency_stop();
            ++stats_.supervisor;
          },
          [&](const crtp::LocalizationEmergencyStopWatchdog&) {
            supervisor_.kick_emergency_watchdog(t_ns);
            ++stats_.supervisor;
          },
          [&]<class T>(const T& m)
            requires kOnSupervisorPort<T>
          {
            if (!supervisor_port()) {
              ++stats_.unsupported;  // no handler on port 9 in this firmware: the packet is dropped
              return;
            }
            ++stats_.supervisor;
            if constexpr (std::is_same_v<T, crtp::SupervisorArm>) {
              const bool ok = supervisor_.request_arming(m.arm);
              reply(out, crtp::SupervisorArmReply{ok, supervisor_.armed()});
            } else if constexpr (std::is_same_v<T, crtp::SupervisorRecover>) {
              const bool ok = supervisor_.request_crash_recovery();
              reply(out, crtp::SupervisorRecoverReply{ok, !supervisor_.crashed()});
            } else if constexpr (std::is_same_v<T, crtp::EmergencyStop>) {
              supervisor_.emergency_stop();
            } else if constexpr (std::is_same_v<T, crtp::EmergencyStopWatchdog>) {
              supervisor_.kick_emergency_watchdog(t_ns);
            } else {
              static_assert(std::is_same_v<T, crtp::SupervisorInfoRequest>);
              const std::uint16_t bits = supervisor_.bitfield();
              const bool all = m.query == crtp::SupervisorQuery::kStateBitfield;
              const auto value = static_cast<std::uint16_t>(all ? bits : (bits & crtp::supervisor_bit(m.query)) != 0);
              reply(out, crtp::SupervisorInfoReply{m.query, value});
            }
          },
          [&](const crtp::PlatformArmRequest& m) {
            reply(out, crtp::PlatformArmReply{supervisor_.request_arming(m.arm), std::nullopt});
            ++stats_.supervisor;
          },
          [&](const crtp::PlatformRecoverRequest&) {
            reply(out, crtp::PlatformRecoverReply{supervisor_.request_crash_recovery(), std::nullopt});
            ++stats_.supervisor;
          },
          [&](const crtp::PlatformUserNotification&) {
            reply(out, crtp::PlatformEmptyReply{});
            ++stats_.telemetry;
          },
          [&](const crtp::PlatformContinuousWave& m) {
            reply(out, m);  // echoed; the emulated radio has no carrier to switch on
            ++stats_.telemetry;
          },
          [&](const crtp::LinkEcho& m) {
            reply(out, m);
            ++stats_.link;
          },
          [&](const crtp::SafelinkRequest& m) {
            reply(out, m);
            ++stats_.link;
          },
          [&](const crtp::NullPacket&) { ++stats_.link; },
          [&](const crtp::LinkSourceRequest&) {
            reply(out, crtp::LinkSourceReply{});
            ++stats_.telemetry;
          },
          [&](const crtp::ProtocolVersionRequest&) {
            reply(out, crtp::ProtocolVersionReply{firmware_.protocol_version});
            ++stats_.telemetry;
          },
          [&](const crtp::FirmwareVersionRequest&) {
            reply(out, crtp::FirmwareVersionReply{kFirmwareVersion});
            ++stats_.telemetry;
          },
          [&](const crtp::DeviceTypeRequest&) {
            reply(out, crtp::DeviceTypeReply{kDeviceType});
            ++stats_.telemetry;
          },
          [&]<class T>(const T& m)
            requires(T::kRoute.port == crtp::Port::kMem)
          {
            reply(out, memory_.handle(m));
            ++stats_.telemetry;
          },
          [&]<class T>(const T& m)
            requires(T::kRoute.port == crtp::Port::kLog)
          {
            reply(out, log_.handle(m, t_ns));
            ++stats_.telemetry;
          },
          [&]<class T>(const T& m)
            requires(T::kRoute.port == crtp::Port::kParam)
          {
            if constexpr (kParamMiscV2<T>) {
              if (!param_misc_v2()) {
                ++stats_.unsupported;  // no handler for it in this firmware's param task: no answer
                return;
              }
            }
            if (const auto r = params_.handle(m)) reply(out, *r);
            // Only a write changes what the vehicle does.
            if constexpr (std::is_same_v<T, crtp::ParamWriteRequest> || std::is_same_v<T, crtp::ParamSetByName>) apply_params();
            ++stats_.telemetry;
          },
      },
      *decoded);
  return out;
}

const MotorOutput& Crazyflie::tick(StampNs now_ns, const model::RigidState& truth, const Eigen::Vector3d& specific_force_mps2) {
  truth_ = truth;
  accelerometer_.sample(specific_force_mps2);
  SupervisorInputs in;
  in.motors_above_idle = std::any_of(motors_.pwm.begin(), motors_.pwm.end(), [&](auto pwm) { return pwm > idle_pwm_; });
  in.setpoint_ns = commander_.stamp_ns();
  in.up_cosine = (truth.attitude * Eigen::Vector3d::UnitZ()).z();
  in.stop_param = stop_param_;
  in.landed_timeout_ns = landed_timeout_ns_;
  supervisor_.update(now_ns, in);
  command_ = commander_.setpoint();
  if (supervisor_.levelling()) command_ = AttitudeCommand{0.0, 0.0, 0.0, command_.thrust_pwm};
  if (!supervisor_.motors_allowed() || battery_.shut_down()) command_ = AttitudeCommand{};
  if (ticks_ % kTicksPerAttitudeUpdate == 0) {
    torque_nm_ = attitude_.update(command_, truth, kTickS * kTicksPerAttitudeUpdate);
  }
  motors_ = power_.distribute(command_.thrust_pwm, torque_nm_, idle_pwm_);
  battery_.draw(power_model_.vehicle_w(motors_.force_n), kTickS);
  battery_.update_power_manager(now_ns);
  if (log_.any_due(now_ns)) {  // the state for the log is built only when a block goes out, not every tick
    for (const crtp::LogData& d : log_.due(now_ns, boot_ns_, onboard_state())) {
      if (auto p = crtp::encode(d)) downlink_.push_back(std::move(*p));
    }
  }
  ++ticks_;
  return motors_;
}

}  // namespace pogo::emulator
