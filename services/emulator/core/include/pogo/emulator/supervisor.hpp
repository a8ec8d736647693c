#pragma once
// The firmware supervisor of the emulated Crazyflie (supervisor.c, crtp_supervisor.c), as far as a
// host can see it:
// - Arming: a Crazyflie 2.1 with the stock build auto-arms once its start-up checks pass, so the
//   emulated one starts armed (is_auto_armed set). Disarm and arm requests are honoured; arming fails
//   only when the vehicle is locked. Disarmed, the motors stay off whatever the setpoints say.
// - Emergency stop (supervisor or the older localization route): motors off and latched ("locked")
//   until the vehicle is restarted; arm and recover do not clear it.
// - Emergency-stop watchdog: after the first kick it must repeat at least every 1 s, or the supervisor
//   makes the emergency stop itself.
// - Crash: tilted more than 60 deg (body z axis below half of up) for more than 1 s is "tumbled", which
//   marks the vehicle crashed: motors off until a recover request succeeds, which it does once the
//   vehicle is upright again.

#include <cstdint>
#include <optional>

#include "pogo/crtp/supervisor.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/model/quad_plant.hpp"

namespace pogo::emulator {

using graph::StampNs;

inline constexpr StampNs kEmergencyWatchdogNs = 1'000'000'000;
inline constexpr StampNs kTumbleNs = 1'000'000'000;

class Supervisor {
 public:
  crtp::SupervisorArmReply arm(bool arm);
  crtp::SupervisorRecoverReply recover();
  void emergency_stop() { locked_ = true; }
  void kick_emergency_watchdog(StampNs t_ns) { watchdog_kick_ns_ = t_ns; }

  /// Once per stabilizer tick: the watchdog and the tumble check.
  void update(StampNs now_ns, const model::RigidState& truth);

  bool motors_allowed() const { return armed_ && !locked_ && !crashed_; }
  bool armed() const { return armed_; }
  bool locked() const { return locked_; }
  bool crashed() const { return crashed_; }
  bool tumbled() const { return tumbled_; }

  /// The state bitfield of SupervisorQuery::kStateBitfield; `flying` = the motors are running.
  std::uint16_t bitfield(bool flying) const;

 private:
  bool armed_ = true;
  bool locked_ = false;
  bool crashed_ = false;
  bool tumbled_ = false;
  std::optional<StampNs> watchdog_kick_ns_;
  std::optional<StampNs> tilted_since_ns_;
};

}  // namespace pogo::emulator
