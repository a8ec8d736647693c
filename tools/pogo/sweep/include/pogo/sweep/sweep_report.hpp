#pragma once
// What `pogo sweep` writes: the per-run CSV, the per-value statistics and summary.md.

#include <filesystem>
#include <string>
#include <vector>

#include "pogo/sim/sweep.hpp"

namespace pogo::cli {

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
  double min = 0.0;
  double max = 0.0;
};
Stats stats_of(const std::vector<double>& v);

/// Hover and bounce statistics at one value of a factor.
struct ValueSummary {
  double value = 0.0;
  Stats hover_sum, hover_norm, bounce_sum, bounce_norm;
  double bounce_count_mean = 0.0;
  int crashes = 0;
  double saving_sum() const { return 1.0 - bounce_sum.mean / hover_sum.mean; }
  double saving_norm() const { return 1.0 - bounce_norm.mean / hover_norm.mean; }
};

/// Groups rows of one factor by value, in value order.
std::vector<ValueSummary> summarize(const std::vector<sim::SweepRow>& rows, sim::Factor factor);

/// DIR/<factor>.csv: value, mode, run, energy_sum, energy_norm, bounces (and touchdowns, crashed).
void write_runs_csv(const std::filesystem::path& path, const std::vector<sim::SweepRow>& rows, sim::Factor factor);
/// The per-value statistics that plot_factor() draws.
void write_factor_table(const std::filesystem::path& path, const std::vector<ValueSummary>& values);

/// One value of a factor in the sweep at dt and in the same sweep at dt/2 (`--check-convergence`): the relative
/// change of each mode's mean energies. The two sweeps see the same noise (each rotor's factor is held over
/// noise.rotor_interval_s, the ground's drawn per touchdown), so the change is the step's own error, including
/// discrete events it moves (a drop a step earlier, a bounce more or less in the run).
struct ValueConvergence {
  double value = 0.0;
  double hover_sum = 0.0, hover_norm = 0.0, bounce_sum = 0.0, bounce_norm = 0.0;
  double worst() const;
};

/// Pairs the values of two summaries of one factor (same values, same order; throws std::invalid_argument else).
std::vector<ValueConvergence> compare_sweeps(const std::vector<ValueSummary>& at_dt, const std::vector<ValueSummary>& at_half_dt);
/// DIR/<factor>_convergence.csv: value and the four relative changes.
void write_convergence_table(const std::filesystem::path& path, const std::vector<ValueConvergence>& values);

struct ReferencePoint {
  std::string contact;  ///< "paper" or "notebook"
  ValueSummary summary;
};

struct SummaryInput {
  std::string command;
  int runs = 0;
  std::string contact;
  int threads = 0;
  double wall_s = 0.0;
  std::size_t total_runs = 0;
  std::vector<ReferencePoint> reference;  ///< both contact models
  std::vector<std::pair<sim::Factor, std::vector<ValueSummary>>> factors;
  double dt_s = 0.0;
  std::vector<std::pair<sim::Factor, std::vector<ValueConvergence>>> convergence;  ///< empty: not checked
};

void write_summary(const std::filesystem::path& path, const SummaryInput& in);

}  // namespace pogo::cli
