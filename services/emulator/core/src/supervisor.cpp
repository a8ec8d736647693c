#include "pogo/emulator/supervisor.hpp"

namespace pogo::emulator {
namespace {

constexpr double kTumbleUpCosine = 0.5;  // 60 degrees of tilt

}  // namespace

crtp::SupervisorArmReply Supervisor::arm(bool arm) {
  if (arm && locked_) return {false, armed_};
  armed_ = arm;
  return {true, armed_};
}

crtp::SupervisorRecoverReply Supervisor::recover() {
  if (locked_) return {false, !crashed_};
  if (crashed_ && !tumbled_) crashed_ = false;
  return {!crashed_, !crashed_};
}

void Supervisor::update(StampNs now_ns, const model::RigidState& truth) {
  if (watchdog_kick_ns_ && now_ns - *watchdog_kick_ns_ > kEmergencyWatchdogNs) locked_ = true;
  const bool tilted = (truth.attitude * Eigen::Vector3d::UnitZ()).z() < kTumbleUpCosine;
  if (!tilted) {
    tilted_since_ns_.reset();
  } else if (!tilted_since_ns_) {
    tilted_since_ns_ = now_ns;
  }
  tumbled_ = tilted_since_ns_ && now_ns - *tilted_since_ns_ > kTumbleNs;
  if (tumbled_) crashed_ = true;
}

std::uint16_t Supervisor::bitfield(bool flying) const {
  using Q = crtp::SupervisorQuery;
  std::uint16_t bits = 0;
  const auto set = [&](Q q, bool on) {
    if (on) bits = static_cast<std::uint16_t>(bits | crtp::supervisor_bit(q));
  };
  set(Q::kCanBeArmed, !locked_);
  set(Q::kIsArmed, armed_);
  set(Q::kIsAutoArmed, true);
  set(Q::kCanFly, motors_allowed());
  set(Q::kIsFlying, flying);
  set(Q::kIsTumbled, tumbled_);
  set(Q::kIsLocked, locked_);
  set(Q::kIsCrashed, crashed_);
  set(Q::kHlControlDisabled, true);  // no high-level commander runs here
  return bits;
}

}  // namespace pogo::emulator
