#pragma once
// The firmware supervisor of the emulated Crazyflie (supervisor.c, supervisor_state_machine.c): a state machine
// evaluated every stabilizer tick, the first matching transition taken.
//
//   PreFlChecksNotPassed -> PreFlChecksPassed        not tumbled
//   PreFlChecksPassed    -> ReadyToFly               armed (auto-arming arms on entering PreFlChecksPassed)
//   ReadyToFly           -> PreFlChecksNotPassed     tumbled or disarmed;   -> Flying   the motors run
//   Flying               -> ExceptFreeFall           setpoint older than 2 s, emergency stop, or disarmed
//                        -> Crashed                  tumbled
//                        -> WarningLevelOut          setpoint older than 500 ms (level attitude, thrust kept)
//                        -> Landed                   the motors have not run above idle for 2 s
//   WarningLevelOut      -> ExceptFreeFall           older than 2 s, tumbled, emergency stop or disarmed
//                        -> Flying                   a fresh setpoint
//   Landed               -> Reset after supervisor.landedTimeout (3 s) -> PreFlChecksNotPassed; -> Flying the motors run
//   ExceptFreeFall       -> Locked                   the motors stop; Locked is left only by a power cycle
//   Crashed              -> PreFlChecksNotPassed     recovered (a recovery request succeeds once no longer tumbled)
//                        -> Locked                   emergency stop
// An emergency stop leads the pre-flight states, ReadyToFly, Flying and WarningLevelOut to ExceptFreeFall, and Crashed
// to Locked; Landed meets it once landedTimeout has brought it back to the pre-flight checks (its motors may not run
// meanwhile without it flying, and Flying meets it). Every state but ReadyToFly, Flying, WarningLevelOut and Landed
// disarms, and only in those four may the motors run. An emergency stop is the supervisor's or the localization's
// command, an expired emergency-stop watchdog (1 s after its first kick), or the param stabilizer.stop set.
// Arming: a request to the state it is in succeeds and changes nothing; arming succeeds only in PreFlChecksPassed;
// disarming always (in flight it locks the vehicle). A stock Crazyflie 2.1 arms itself (auto_arm); a build with
// CONFIG_MOTORS_REQUIRE_ARMING (the 2.1 Brushless) waits for a client to arm it.
// Tumbled: the body's up axis below 60 degrees of tilt for more than 1 s, or upside down (past about 102 degrees)
// for more than 100 ms; the firmware reads the accelerometer's z, the emulator the true attitude (a long phase of low
// thrust, which the firmware's accelerometer would also read as a tilt, is not one here). Not modelled: newer
// firmware's preflight timeout (supervisor.prefltTimeout, which the shipped descriptions do not have). The state
// bitfield as supervisor.c's: can fly while the motors may run, flying in Flying and WarningLevelOut.

#include <cstdint>
#include <optional>

#include "pogo/crtp/supervisor.hpp"
#include "pogo/graph/samples.hpp"

namespace pogo::emulator {

using graph::StampNs;

inline constexpr StampNs kEmergencyWatchdogNs = 1'000'000'000;
inline constexpr StampNs kTumbleNs = 1'000'000'000;
inline constexpr StampNs kUpsideDownNs = 100'000'000;
inline constexpr StampNs kWdtWarningNs = 500'000'000;
inline constexpr StampNs kWdtTimeoutNs = 2'000'000'000;
inline constexpr StampNs kIsFlyingHysteresisNs = 2'000'000'000;

enum class SupervisorState : std::uint8_t {
  kNotInitialized,
  kPreFlChecksNotPassed,
  kPreFlChecksPassed,
  kReadyToFly,
  kFlying,
  kLanded,
  kReset,
  kWarningLevelOut,
  kExceptFreeFall,
  kLocked,
  kCrashed,
};
const char* supervisor_state_name(SupervisorState s);

/// What the supervisor looks at on each tick.
struct SupervisorInputs {
  bool motors_above_idle = false;        ///< a motor ran above powerDist.idleThrust this tick
  std::optional<StampNs> setpoint_ns;    ///< when the newest setpoint arrived (none since boot: the age runs from boot)
  double up_cosine = 1.0;                ///< the body z axis's component along world up
  bool stop_param = false;               ///< stabilizer.stop is non-zero
  StampNs landed_timeout_ns = 3'000'000'000;  ///< supervisor.landedTimeout
};

class Supervisor {
 public:
  /// Booted: its start-up checks passed, in PreFlChecksPassed, or ReadyToFly when it arms itself.
  Supervisor(bool auto_arm, StampNs boot_ns);

  bool request_arming(bool arm);
  bool request_crash_recovery();
  void emergency_stop() { emergency_stop_ = true; }
  void kick_emergency_watchdog(StampNs t_ns) { watchdog_kick_ns_ = t_ns; }

  void update(StampNs now_ns, const SupervisorInputs& in);

  SupervisorState state() const { return state_; }
  bool motors_allowed() const;
  /// WarningLevelOut: the setpoint's attitude is replaced by level, its thrust kept.
  bool levelling() const { return state_ == SupervisorState::kWarningLevelOut; }
  bool armed() const { return armed_; }
  bool locked() const { return state_ == SupervisorState::kLocked; }
  bool crashed() const { return crashed_; }
  bool tumbled() const { return tumbled_; }
  /// Flying or WarningLevelOut: sys.isFlying and the state bitfield's bit.
  bool flying() const { return state_ == SupervisorState::kFlying || state_ == SupervisorState::kWarningLevelOut; }

  /// The state bitfield of SupervisorQuery::kStateBitfield and the log variable supervisor.info.
  std::uint16_t bitfield() const;

 private:
  SupervisorState next(const SupervisorInputs& in, StampNs now_ns) const;
  void enter(SupervisorState s, StampNs now_ns);

  bool auto_arm_;
  StampNs boot_ns_;
  SupervisorState state_ = SupervisorState::kNotInitialized;
  bool armed_ = false;
  bool crashed_ = false;
  bool tumbled_ = false;
  bool is_flying_ = false;
  bool emergency_stop_ = false;
  bool emergency_ = false;  // this tick's emergency-stop condition
  std::optional<StampNs> watchdog_kick_ns_;
  std::optional<StampNs> tilted_since_ns_;
  std::optional<StampNs> upside_down_since_ns_;
  std::optional<StampNs> above_idle_ns_;
  StampNs landed_ns_ = 0;
};

}  // namespace pogo::emulator
