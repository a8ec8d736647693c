#include "pogo/emulator/supervisor.hpp"

namespace pogo::emulator {
namespace {

constexpr double kTiltedUpCosine = 0.5;       // 60 degrees of tilt: the firmware's accZ < 0.5 g
constexpr double kUpsideDownUpCosine = -0.2;  // accZ < -0.2 g

bool for_longer(const std::optional<StampNs>& since, StampNs now_ns, StampNs limit_ns) {
  return since && now_ns - *since > limit_ns;
}

}  // namespace

const char* supervisor_state_name(SupervisorState s) {
  switch (s) {
    case SupervisorState::kNotInitialized: return "NotInitialized";
    case SupervisorState::kPreFlChecksNotPassed: return "PreFlChecksNotPassed";
    case SupervisorState::kPreFlChecksPassed: return "PreFlChecksPassed";
    case SupervisorState::kReadyToFly: return "ReadyToFly";
    case SupervisorState::kFlying: return "Flying";
    case SupervisorState::kLanded: return "Landed";
    case SupervisorState::kReset: return "Reset";
    case SupervisorState::kWarningLevelOut: return "WarningLevelOut";
    case SupervisorState::kExceptFreeFall: return "ExceptFreeFall";
    case SupervisorState::kLocked: return "Locked";
    case SupervisorState::kCrashed: return "Crashed";
  }
  return "?";
}

Supervisor::Supervisor(bool auto_arm, StampNs boot_ns) : auto_arm_(auto_arm), boot_ns_(boot_ns) {
  // The firmware's start-up checks, passed long before a client can reach it (an upright vehicle, no setpoint yet).
  enter(SupervisorState::kPreFlChecksNotPassed, boot_ns);
  enter(SupervisorState::kPreFlChecksPassed, boot_ns);
  if (armed_) enter(SupervisorState::kReadyToFly, boot_ns);
}

bool Supervisor::request_arming(bool arm) {
  if (arm == armed_) return true;
  if (arm && state_ != SupervisorState::kPreFlChecksPassed) return false;
  armed_ = arm;
  return true;
}

bool Supervisor::request_crash_recovery() {
  if (!crashed_) return true;
  if (tumbled_) return false;
  crashed_ = false;
  return true;
}

bool Supervisor::motors_allowed() const {
  switch (state_) {
    case SupervisorState::kReadyToFly:
    case SupervisorState::kFlying:
    case SupervisorState::kWarningLevelOut:
    case SupervisorState::kLanded: return true;
    default: return false;
  }
}

SupervisorState Supervisor::next(const SupervisorInputs& in, StampNs now_ns) const {
  using S = SupervisorState;
  const StampNs age = now_ns - in.setpoint_ns.value_or(boot_ns_);
  const bool warning = age > kWdtWarningNs;
  const bool timeout = age > kWdtTimeoutNs;
  switch (state_) {
    case S::kNotInitialized: return S::kPreFlChecksNotPassed;
    case S::kPreFlChecksNotPassed:
      if (emergency_) return S::kExceptFreeFall;
      return tumbled_ ? state_ : S::kPreFlChecksPassed;
    case S::kPreFlChecksPassed:
      if (emergency_) return S::kExceptFreeFall;
      if (tumbled_) return S::kPreFlChecksNotPassed;
      return armed_ ? S::kReadyToFly : state_;
    case S::kReadyToFly:
      if (emergency_) return S::kExceptFreeFall;
      if (tumbled_ || !armed_) return S::kPreFlChecksNotPassed;
      return is_flying_ ? S::kFlying : state_;
    case S::kFlying:
      if (timeout || emergency_ || !armed_) return S::kExceptFreeFall;
      if (tumbled_) return S::kCrashed;
      if (warning) return S::kWarningLevelOut;
      return is_flying_ ? state_ : S::kLanded;
    case S::kWarningLevelOut:
      if (timeout || tumbled_ || emergency_ || !armed_) return S::kExceptFreeFall;
      return warning ? state_ : S::kFlying;
    case S::kLanded:
      if (now_ns - landed_ns_ > in.landed_timeout_ns) return S::kReset;
      return is_flying_ ? S::kFlying : state_;
    case S::kReset: return S::kPreFlChecksNotPassed;
    case S::kExceptFreeFall: return S::kLocked;
    case S::kLocked: return state_;
    case S::kCrashed:
      if (emergency_) return S::kLocked;
      return crashed_ || tumbled_ ? state_ : S::kPreFlChecksNotPassed;
  }
  return state_;
}

void Supervisor::enter(SupervisorState s, StampNs now_ns) {
  using S = SupervisorState;
  state_ = s;
  if (s == S::kLanded) landed_ns_ = now_ns;
  if (s == S::kCrashed) crashed_ = true;
  if (!motors_allowed()) armed_ = false;
  if (s == S::kPreFlChecksPassed && auto_arm_) armed_ = true;
}

void Supervisor::update(StampNs now_ns, const SupervisorInputs& in) {
  if (in.motors_above_idle) above_idle_ns_ = now_ns;
  is_flying_ = above_idle_ns_ && now_ns - *above_idle_ns_ <= kIsFlyingHysteresisNs;
  const bool tilted = in.up_cosine < kTiltedUpCosine;
  const bool upside_down = in.up_cosine < kUpsideDownUpCosine;
  if (!tilted) tilted_since_ns_.reset();
  else if (!tilted_since_ns_) tilted_since_ns_ = now_ns;
  if (!upside_down) upside_down_since_ns_.reset();
  else if (!upside_down_since_ns_) upside_down_since_ns_ = now_ns;
  tumbled_ = for_longer(tilted_since_ns_, now_ns, kTumbleNs) || for_longer(upside_down_since_ns_, now_ns, kUpsideDownNs);
  emergency_ = emergency_stop_ || in.stop_param || for_longer(watchdog_kick_ns_, now_ns, kEmergencyWatchdogNs);
  const SupervisorState s = next(in, now_ns);
  if (s != state_) enter(s, now_ns);
}

std::uint16_t Supervisor::bitfield() const {
  using Q = crtp::SupervisorQuery;
  std::uint16_t bits = 0;
  const auto set = [&](Q q, bool on) {
    if (on) bits = static_cast<std::uint16_t>(bits | crtp::supervisor_bit(q));
  };
  set(Q::kCanBeArmed, state_ == SupervisorState::kPreFlChecksPassed);
  set(Q::kIsArmed, armed_);
  set(Q::kIsAutoArmed, auto_arm_);
  set(Q::kCanFly, motors_allowed());
  set(Q::kIsFlying, flying());
  set(Q::kIsTumbled, tumbled_);
  set(Q::kIsLocked, state_ == SupervisorState::kLocked);
  set(Q::kIsCrashed, crashed_);
  set(Q::kHlControlDisabled, true);  // no high-level commander runs here
  return bits;
}

}  // namespace pogo::emulator
