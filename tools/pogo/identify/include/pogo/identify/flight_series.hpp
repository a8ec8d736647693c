#pragma once
// One vehicle's recorded flight as the identifier reads it: what a lab records (the mocap's poses, the controller's
// commands, the vehicle's telemetry), never the emulator's truth. Times are seconds from the flight's first pose.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pogo/crazyflie/thrust_curve.hpp"
#include "pogo/report/recording.hpp"

namespace pogo::identify {

struct SeriesOptions {
  bool use_telemetry = true;  ///< false: as a lab without telemetry (mocap and commands only)
  /// Exposure to arrival at the mocap bridge, for poses whose mocap sends no exposure stamp of its own [s].
  double assumed_mocap_latency_s = 0.0;
};

struct FlightSeries {
  std::string name;
  report::VehicleId vehicle_id = 0;
  report::StampNs origin_ns = 0;  ///< t = 0: the first tracked pose's exposure
  /// True when every pose carried the mocap's own exposure stamp (NatNet's precision timestamp, VRPN's report time);
  /// false when some exposures are arrival minus assumed_mocap_latency_s.
  bool exposure_from_source = true;
  // Tracked poses, by exposure time, ascending.
  std::vector<double> pose_t_s;
  std::vector<Eigen::Vector3d> position_m;
  std::vector<double> up_cosine;  ///< b3 . e3 of the body's attitude
  // Commands by stamp: the collective thrust asked (0 for stop and emergency stop) [N].
  std::vector<double> command_t_s;
  std::vector<double> command_thrust_n;
  // Telemetry with motor PWMs, by the vehicle's stamp; empty without telemetry.
  std::vector<double> telemetry_t_s;
  std::vector<double> motor_sum_n;  ///< sum over the motors of the thrust curve at their PWM [N]
  std::vector<double> base_n;       ///< four times the curve at the base thrust (stabilizer.thrust) [N]

  bool has_telemetry() const { return !telemetry_t_s.empty(); }
};

/// The vehicles with poses in the recording, ascending.
std::vector<report::VehicleId> vehicles_in(const report::Recording& rec);

/// Throws std::invalid_argument naming the flight when the vehicle has fewer than 60 tracked poses or no command.
FlightSeries extract_series(const report::Recording& rec, report::VehicleId vehicle, const std::string& name,
                            const SeriesOptions& options, const crazyflie::ThrustCurve& curve);

}  // namespace pogo::identify
