#pragma once
// One emulated Crazyflie 2.1: CRTP packets in, per-motor forces out, as its firmware would produce them. Packets are
// applied when they arrive (the firmware's CRTP task stamps setpoints at once); tick() is one 1 kHz stabilizer loop:
// the supervisor's state machine (supervisor.hpp: arming, the setpoint watchdog's level-out and lock, crashes, the
// emergency stop), the attitude controller on every second tick (500 Hz) and the power distribution on every tick.
//
// What it answers, as the firmware does (firmware_description.hpp for the TOCs it serves):
//   link        echo, the link source ("Bitcraze Crazyflie"), Safelink; null packets get no answer from the firmware
//   platform    the protocol version (firmware.protocol_version), firmware version and device type; arming and crash
//               recovery on the platform port ([cmd, success]); continuous wave echoed; a user notification with an
//               empty packet
//   supervisor  port 9 (arm, recover, emergency stop and its watchdog, state queries) only from protocol version 12,
//               as the firmware that introduced it; below, its packets are dropped (counted: unsupported) and cflib
//               arms on the platform port
//   log, param  log.c and param_logic.c (onboard_log.hpp, onboard_params.hpp); started log blocks are sent as they
//               fall due (take_downlink())
//   memory      crtp_mem.c with a bare Crazyflie 2.1's memories (onboard_memory.hpp)
// A 1S LiPo and the power manager (battery.hpp) are drawn on by the rotors' power; at shut-down the motors stop for
// good. External position and pose packets are accepted and counted only: the onboard controller flies on the
// plant's true state (see attitude_controller.hpp). Generic setpoints that need the onboard position controller
// (velocity, z-distance, hover, full state, position) are counted as unsupported and ignored. Every packet that is not
// one well-formed uplink message is counted and dropped. What survives a power cycle (the EEPROM, stored params) is
// non_volatile(), handed to the next one's constructor.

#include <cstdint>
#include <memory>
#include <vector>

#include "pogo/crtp/packet.hpp"
#include "pogo/emulator/accelerometer.hpp"
#include "pogo/emulator/attitude_controller.hpp"
#include "pogo/emulator/battery.hpp"
#include "pogo/emulator/commander.hpp"
#include "pogo/emulator/firmware_description.hpp"
#include "pogo/emulator/onboard_log.hpp"
#include "pogo/emulator/onboard_memory.hpp"
#include "pogo/emulator/onboard_params.hpp"
#include "pogo/model/rotor_power.hpp"
#include "pogo/emulator/power_distribution.hpp"
#include "pogo/emulator/supervisor.hpp"

namespace pogo::emulator {

/// Which firmware the vehicle runs.
struct FirmwareConfig {
  std::shared_ptr<const FirmwareDescription> description;  ///< the TOCs it serves; required
  /// 7: the 2023-2025 firmware (the SITL build's; arming on the platform port); 12: the supervisor port as well.
  std::int32_t protocol_version = 7;
  bool auto_arm = true;  ///< a stock Crazyflie 2.1; false: CONFIG_MOTORS_REQUIRE_ARMING
  void validate() const;  ///< std::invalid_argument naming firmware.<key>
};

/// What a power cycle keeps.
struct NonVolatile {
  std::vector<std::uint8_t> eeprom;  ///< empty: a blank EEPROM
  StoredParams params;
};

struct CrazyflieStats {
  std::uint64_t packets = 0;          ///< every packet handed in
  std::uint64_t decode_errors = 0;    ///< malformed, or on a port or type the codec does not model
  std::uint64_t rejected = 0;         ///< well formed but failing the commander's range checks
  std::uint64_t setpoints = 0;        ///< accepted RPYT setpoints
  std::uint64_t stops = 0;            ///< generic stop setpoints
  std::uint64_t notify_stops = 0;
  std::uint64_t unsupported = 0;      ///< setpoints for the onboard position controller; port 9 below protocol 12
  std::uint64_t external_poses = 0;   ///< external position, pose, packed pose and packed position
  std::uint64_t supervisor = 0;       ///< arm, recover, queries, emergency stops and their watchdog (either port)
  std::uint64_t link = 0;             ///< null packets, echo, Safelink
  std::uint64_t telemetry = 0;        ///< log, param, memory and platform-version requests answered
  bool operator==(const CrazyflieStats&) const = default;
};

class Crazyflie {
 public:
  /// The firmware knows the airframe exactly (the plant's own parameters). Throws std::invalid_argument for a firmware
  /// configuration validate() refuses.
  Crazyflie(const model::QuadParams& vehicle, const AttitudeGains& gains, std::uint64_t seed, const BatteryParams& battery,
            StampNs boot_ns, const FirmwareConfig& firmware, NonVolatile non_volatile = {});

  /// Handles one packet received at t_ns; returns what the vehicle sends back.
  std::vector<crtp::Packet> receive(const crtp::Packet& packet, StampNs t_ns);

  /// One stabilizer tick at now_ns on the vehicle's true state and the specific force its accelerometer feels (body
  /// frame, m/s^2); the motors hold until the next one.
  const MotorOutput& tick(StampNs now_ns, const model::RigidState& truth, const Eigen::Vector3d& specific_force_mps2);

  static constexpr double kTickS = 1e-3;
  static constexpr int kTicksPerAttitudeUpdate = 2;

  /// Log data that fell due since the last call, for the host (sent without waiting for an uplink packet, as the
  /// emulator's UDP link may; a radio would carry it in its next ACKs).
  std::vector<crtp::Packet> take_downlink();

  const MotorOutput& motors() const { return motors_; }
  const Battery& battery() const { return battery_; }
  const OnboardLog& log() const { return log_; }
  const OnboardParams& params() const { return params_; }
  const OnboardMemory& memory() const { return memory_; }
  NonVolatile non_volatile() const { return {memory_.eeprom(), params_.stored()}; }
  /// What the log variables read now (the newest tick's truth).
  OnboardState onboard_state() const;
  const AttitudeCommand& command() const { return command_; }  ///< what the last tick flew
  const CrazyflieStats& stats() const { return stats_; }
  const Commander& commander() const { return commander_; }
  const Supervisor& supervisor() const { return supervisor_; }
  const FirmwareConfig& firmware() const { return firmware_; }

 private:
  bool supervisor_port() const { return firmware_.protocol_version >= 12; }
  /// The param misc commands 7 and 8 (the v2 extended type and default value), which the firmware of protocol 7 does
  /// not answer (its param task answers 0 and 2 to 6 only).
  bool param_misc_v2() const { return firmware_.protocol_version >= 12; }
  void apply_params();

  FirmwareConfig firmware_;
  Commander commander_;
  Supervisor supervisor_;
  AttitudeController attitude_;
  PowerDistribution power_;
  AttitudeCommand command_;
  Eigen::Vector3d torque_nm_ = Eigen::Vector3d::Zero();
  MotorOutput motors_;
  model::RotorPower power_model_;
  Battery battery_;
  OnboardLog log_;
  OnboardParams params_;
  OnboardMemory memory_;
  model::RigidState truth_;
  Accelerometer accelerometer_;
  StampNs boot_ns_;
  std::uint32_t idle_pwm_ = 0;
  bool stop_param_ = false;
  StampNs landed_timeout_ns_ = 3'000'000'000;
  std::vector<crtp::Packet> downlink_;
  std::uint64_t ticks_ = 0;
  CrazyflieStats stats_;
};

}  // namespace pogo::emulator
