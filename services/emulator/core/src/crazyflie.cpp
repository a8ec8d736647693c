#include "pogo/emulator/crazyflie.hpp"

#include <variant>

#include "pogo/crtp/codec.hpp"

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

}  // namespace

Crazyflie::Crazyflie(const model::QuadParams& vehicle, const AttitudeGains& gains, std::uint64_t seed)
    : attitude_(gains, vehicle, seed), power_(vehicle) {}

bool Crazyflie::flying() const {
  for (const auto pwm : motors_.pwm) {
    if (pwm > 0) return true;
  }
  return false;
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
          [&](const crtp::EmergencyStop&) {
            supervisor_.emergency_stop();
            ++stats_.supervisor;
          },
          [&](const crtp::LocalizationEmergencyStopWatchdog&) {
            supervisor_.kick_emergency_watchdog(t_ns);
            ++stats_.supervisor;
          },
          [&](const crtp::EmergencyStopWatchdog&) {
            supervisor_.kick_emergency_watchdog(t_ns);
            ++stats_.supervisor;
          },
          [&](const crtp::SupervisorArm& m) {
            reply(out, supervisor_.arm(m.arm));
            ++stats_.supervisor;
          },
          [&](const crtp::SupervisorRecover&) {
            reply(out, supervisor_.recover());
            ++stats_.supervisor;
          },
          [&](const crtp::SupervisorInfoRequest& m) {
            const std::uint16_t bits = supervisor_.bitfield(flying());
            const bool all = m.query == crtp::SupervisorQuery::kStateBitfield;
            const auto value = static_cast<std::uint16_t>(all ? bits : (bits & crtp::supervisor_bit(m.query)) != 0);
            reply(out, crtp::SupervisorInfoReply{m.query, value});
            ++stats_.supervisor;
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
      },
      *decoded);
  return out;
}

const MotorOutput& Crazyflie::tick(StampNs now_ns, const model::RigidState& truth) {
  supervisor_.update(now_ns, truth);
  command_ = commander_.command(now_ns);
  if (!supervisor_.motors_allowed()) command_.thrust_pwm = 0;
  if (ticks_ % kTicksPerAttitudeUpdate == 0) {
    torque_nm_ = attitude_.update(command_, truth, kTickS * kTicksPerAttitudeUpdate);
  }
  motors_ = power_.distribute(command_.thrust_pwm, torque_nm_);
  ++ticks_;
  return motors_;
}

}  // namespace pogo::emulator
