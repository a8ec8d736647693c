#pragma once
// The experiment's results height by height: the saving of bouncing against hovering for the same time with its 95 %
// interval over the repeats (the ratio estimator over the flights, each hover paired with its own bounce), bounces and
// hard stops, and the summary.md that sets them beside the paper's section VI-B. Pure.

#include <filesystem>
#include <string>
#include <vector>

#include "pogo/experiment/flight_result.hpp"
#include "pogo/sim/statistics.hpp"

namespace pogo::experiment {

struct HeightSummary {
  double height_m = 0.0;
  int flights = 0;
  sim::Stats hover_j, bounce_j;
  sim::Saving saving_j, saving_sum;
  sim::Stats bounces;
  int hard_stops = -1;          ///< over every flight; -1 when no flight knew (no emulator truth)
  int bottomed_flights = 0;     ///< flights with a hard stop
  sim::Stats hover_rms_error_m;
  int landings = 0;                     ///< flights whose landing came to rest (measured)
  int upright_landings = 0;             ///< of them, ending upright
  double max_impact_speed_mps = 0.0;    ///< the hardest landing's (landing_meter.hpp)
  double max_tilt_rate_radps = 0.0;
};

/// One summary per height that has flights, in the order of `heights_m`.
std::vector<HeightSummary> summarize(const std::vector<FlightResult>& flights, const std::vector<double>& heights_m);

struct ExperimentContext {
  std::string graph;            ///< the launch file's graph name, or "running graph"
  std::string energy_source;    ///< where the energy came from
  int repeats = 0;
  double duration_s = 0.0;
  std::vector<std::string> notes;  ///< flights not flown and why, the stop's reason
};

/// summary.md: the figure, the table, the comparison with the paper, what was not measured.
std::string render_markdown(const std::vector<HeightSummary>& heights, const ExperimentContext& context);
/// saving_per_height.csv
void write_table_csv(const std::filesystem::path& path, const std::vector<HeightSummary>& heights);

}  // namespace pogo::experiment
