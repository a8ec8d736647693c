#pragma once
// Parameters of the radio bridge core (deploy/radio_bridge.yaml). validate() throws std::invalid_argument
// naming the field; load_params() reports it, and every file problem, as config::ParamError naming the
// file and the key.

#include "pogo/config/param_file.hpp"
#include "pogo/radio_bridge/legacy_thrust.hpp"
#include "pogo/radio_bridge/telemetry_client.hpp"

namespace pogo::radio_bridge {

/// What the bridge does for a vehicle that was flying when its commands went stale (a dead or stalled
/// controller): level at a thrust a little below the weight, so it sinks, until the mocap pose shows it at
/// the ground, then motors off; bounded in time for a vehicle it cannot see.
struct StaleDescent {
  double thrust_n = 0.29;          ///< collective thrust of the level descent
  double landed_height_m = 0.03;   ///< a fresh pose at or below: touchdown, motors off
  /// Below this height a pose higher than the lowest of the descent (by kReboundRiseM) is a rebound off the
  /// spring: touchdown happened between two mocap frames; motors off.
  double rebound_below_m = 0.1;
  double pose_timeout_s = 0.1;     ///< an older pose does not count
  double max_s = 2.0;              ///< motors off after this long in any case
  /// The vehicle's acc.z (its telemetry) this high in a level descent: the foot landed, motors off, with no pose
  /// needed (crazyflie/felt_touchdown.hpp).
  double impact_g = 2.0;
};

struct Params {
  ThrustCurveParams curve;
  ThrustFloor floor;
  /// Commands beyond these are refused, not clamped: the controller limits itself well inside them, so
  /// a command outside means a bug upstream.
  double max_thrust_n = 0.48;
  double max_angle_rad = 0.6;
  double max_yaw_rate_radps = 3.5;
  /// No fresh command for this long: stop setpoints. Also the age beyond which a fly command is refused.
  double command_timeout_s = 0.1;
  /// The stop setpoints' period while no command is fresh (the first goes out at once): often enough for the
  /// firmware's watchdog (a vehicle still flying is levelled 0.5 s after its last setpoint and locked at 2 s), and no
  /// more, as fifteen vehicles may share one radio.
  double stop_period_s = 0.1;
  double pose_rate_hz = 100.0;  ///< external poses forwarded at most this often on average
  /// Vehicles on Crazyradios get their poses as packed poses broadcast on their dongle's channel (pose_broadcast.hpp);
  /// false: one acknowledged external pose per vehicle. Links over UDP are always one pose per vehicle.
  bool pose_broadcast = false;
  /// A vehicle's commands come from one controller (command_owner.hpp); another writer takes over only
  /// after the owner has been silent this long.
  double owner_release_s = 0.5;
  /// A bridge that has not yet had a command waits this long from its first tick before it sends stops: it may
  /// have been restarted under a vehicle in flight whose controller it has not discovered yet (DDS discovery takes
  /// a few hundred ms), and the firmware's own watchdog levels the vehicle at 0.5 s meanwhile (and locks it at 2 s).
  double startup_grace_s = 0.4;
  StaleDescent descent;
  TelemetryParams telemetry;
  void validate() const;
};

Params load_params(const config::ParamFile& file);

}  // namespace pogo::radio_bridge
