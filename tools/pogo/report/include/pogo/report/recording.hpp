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
  std::vector<graph::MocapPose> poses;
  std::vector<graph::VehicleState> states;
  std::vector<graph::ControlCommand> commands;
  std::vector<graph::Goal> goals;
  std::vector<graph::EmulatorTruth> truth;
  std::vector<graph::RadioLinkStatus> radio;
  std::vector<graph::RadioTelemetry> telemetry;
  std::vector<graph::ClockOffset> clock;  ///< every service's measures of the others' clocks (pogo/clock/offset)
  /// Per service name (pogo/status), when each of its runs began, ascending: more than one means it was
  /// restarted during the recording.
  std::map<std::string, std::vector<StampNs>> service_runs;
};

}  // namespace pogo::report
