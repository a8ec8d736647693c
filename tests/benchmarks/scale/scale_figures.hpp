#pragma once
// The figures of the benchmark of scale (bench_scale.sh): for one fleet size, from the radio bridge's hop trace, the
// processes' CPU times and the mission's result, what issue 14 asks for: CPU per process, latency per hop and end to
// end, the last command of each frame after the frame, and rates and losses per vehicle. Pure: no DDS, no clock.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "nlohmann/json.hpp"
#include "pogo/report/flight_summary.hpp"
#include "pogo/service/hop_trace.hpp"

namespace pogo::bench {

/// A process's CPU time (user + system, s) at the start and the end of the window.
struct ProcessCpu {
  std::string name;
  double start_s = 0.0;
  double end_s = 0.0;
};

struct ScaleInput {
  int vehicles = 0;
  std::int64_t from_ns = 0;  ///< the window: frames that reached the mocap bridge in it
  std::int64_t to_ns = 0;
  double mocap_rate_hz = 60.0;
  std::vector<ProcessCpu> cpu;  ///< the graph's processes and the tool's
  std::string tool;             ///< which of cpu is the flying tool (not part of the graph)
  int flown = 0;                ///< vehicles that flew the whole mission
};

struct ScaleFigures {
  int vehicles = 0;
  double window_s = 0.0;
  std::map<std::string, double> cpu_percent;  ///< of one core, per process
  double graph_cpu_percent = 0.0;             ///< the graph's processes together (the tool left out)
  report::LatencySummary end_to_end, pose_hop, state_hop, command_hop, send;
  report::LatencySummary last_of_frame;  ///< per frame: its last fly command out, after the frame reached the bridge
  double min_rate_hz = 0.0;              ///< the slowest vehicle's fly commands per second
  double median_rate_hz = 0.0;
  std::size_t lost_commands = 0;  ///< frames in a vehicle's run of fly commands without one for it
  int vehicles_commanded = 0;     ///< vehicles with fly commands in the window
  int flown = 0;
};

ScaleFigures scale_figures(const ScaleInput& in, const std::vector<service::HopStamps>& rows);
nlohmann::ordered_json to_json(const ScaleFigures& f);
ScaleFigures scale_figures_from_json(const nlohmann::json& j);

/// The table (one row per fleet size), each line ending in a newline.
std::string format_scale_table(const std::vector<ScaleFigures>& runs);

}  // namespace pogo::bench
