#pragma once
// A recorded flight as decoded series: what the report analyses. Filled from an MCAP file by the
// `pogo report` command; plain C++ (no DDS), so the analysis can be tested on synthetic series.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "pogo/graph/samples.hpp"

namespace pogo::report {

using graph::StampNs;
using graph::VehicleId;

/// The emulator's ground truth (pogo/emulator/truth), the fields the report uses.
struct Truth {
  VehicleId vehicle_id = 0;
  StampNs stamp_ns = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  bool contact = false;
  double spring_length_m = 0.0;
  double spring_force_n = 0.0;
  std::array<double, 4> rotor_force_n{};  ///< M1..M4
  double energy_sum_ns = 0.0;   ///< the meter since the emulator's last reset (paper eq. 7)
  double energy_norm_ns = 0.0;
};

/// The radio bridge's status (pogo/radio/status), the fields the report uses.
struct RadioStatus {
  VehicleId vehicle_id = 0;
  StampNs stamp_ns = 0;
  double command_age_s = -1.0;
  std::vector<std::uint32_t> latency_us;  ///< end-to-end, one per command sent since the previous status
};

/// Messages of one topic in the file.
struct TopicTally {
  std::string topic;
  std::string type;          ///< schema name
  std::uint64_t messages = 0;
  std::uint64_t rejected = 0;  ///< could not be decoded, or refused (non-finite values, unknown enums)
  StampNs first_log_ns = 0;
  StampNs last_log_ns = 0;

  void add(StampNs log_time_ns);
};

struct Recording {
  StampNs start_ns = 0;  ///< first log time read
  StampNs end_ns = 0;    ///< last log time read
  bool damaged = false;  ///< truncated or corrupt: only a readable part is here
  std::string damage;    ///< the reader's account of it
  std::vector<TopicTally> topics;
  // Each in log-time order, as the file holds them.
  std::vector<graph::Pose> poses;
  std::vector<graph::State> states;
  std::vector<graph::Command> commands;
  std::vector<graph::Goal> goals;
  std::vector<Truth> truth;
  std::vector<RadioStatus> radio;
  /// Per service name (pogo/status), when each of its runs began, ascending: more than one means it was
  /// restarted during the recording.
  std::map<std::string, std::vector<StampNs>> service_runs;
};

}  // namespace pogo::report
