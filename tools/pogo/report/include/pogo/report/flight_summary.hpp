#pragma once
// What the demo measures, in one place for `pogo mission` (live, sample by sample) and `pogo report`
// (from a recording): when a hover has settled, bounce drops, the position RMS error, energy of
// bouncing against hovering for the same time in both metrics, latency percentiles, and the summary
// text both print. Pure: no clock, no messaging; times are handed in.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pogo/control/bounce_hover_logic.hpp"
#include "pogo/report/landing_meter.hpp"

namespace pogo::report {

/// A hover counts as settled once the vehicle has stayed within kSettleRadiusM of the goal, slower than
/// kSettleSpeedMps, for more than kSettleHoldS.
inline constexpr double kSettleRadiusM = 0.05;
inline constexpr double kSettleSpeedMps = 0.1;
inline constexpr double kSettleHoldS = 2.0;

class SettleDetector {
 public:
  /// Feeds one sample; true once the hover has settled (and then while it stays close).
  bool update(double t_s, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps,
              const Eigen::Vector3d& goal_m);

 private:
  double close_since_s_ = -1.0;
};

/// Counts the drops the Bounce-Hover Controller starts: each entry into DESCEND.
class DropCounter {
 public:
  /// Feeds the phase of the next command; true when it starts a drop.
  bool update(control::Phase phase);
  int drops() const { return drops_; }

 private:
  control::Phase last_ = control::Phase::kHover;
  int drops_ = 0;
};

/// Root mean square of position errors.
class RmsError {
 public:
  void add(const Eigen::Vector3d& error_m) {
    sum_sq_ += error_m.squaredNorm();
    ++n_;
  }
  double rms_m() const;
  std::size_t samples() const { return n_; }

 private:
  double sum_sq_ = 0.0;
  std::size_t n_ = 0;
};

/// The running energy meters of the plant (eq. 7 and norm in N s, the rotor power model in J) at a time.
struct EnergyReading {
  double t_s = 0.0;
  double energy_sum_newton_s = 0.0;   ///< paper eq. 7: integral of sum f_i
  double energy_norm_newton_s = 0.0;  ///< integral of |f|
  double energy_j = 0.0;              ///< the rotor power model's electrical energy
};

/// Bouncing against hovering for the same time: the hover's energy rate times the bounce's duration.
struct EnergyComparison {
  double bounce_time_s = 0.0;
  double bounce_sum_ns = 0.0;
  double bounce_norm_ns = 0.0;
  double bounce_j = 0.0;
  double hover_rate_sum_n = 0.0;   ///< eq. 7 energy per second of steady hover
  double hover_rate_norm_n = 0.0;
  double hover_power_w = 0.0;      ///< the rotor power model's power in steady hover

  double hover_same_time_sum_ns() const { return hover_rate_sum_n * bounce_time_s; }
  double hover_same_time_norm_ns() const { return hover_rate_norm_n * bounce_time_s; }
  double hover_same_time_j() const { return hover_power_w * bounce_time_s; }
  double saving_sum() const { return 1.0 - bounce_sum_ns / hover_same_time_sum_ns(); }
  double saving_norm() const { return 1.0 - bounce_norm_ns / hover_same_time_norm_ns(); }
  double saving_j() const { return 1.0 - bounce_j / hover_same_time_j(); }
};

/// From the meters at the start and end of a steady hover and of whole bounce cycles.
EnergyComparison compare_energy(const EnergyReading& hover_start, const EnergyReading& hover_end,
                                const EnergyReading& bounce_start, const EnergyReading& bounce_end);

/// The sample at rank floor(q n) of the sorted values (q = 1: the largest); NaN when there are none.
double percentile(std::vector<std::uint32_t> values_us, double q);

struct LatencySummary {
  std::size_t samples = 0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};
LatencySummary summarize_latency(const std::vector<std::uint32_t>& latency_us);

/// The demo's headline numbers.
struct FlightSummary {
  int bounces = 0;  ///< whole bounce cycles in the energy window
  int touchdowns = -1;  ///< in the energy window; -1: not known (no emulator truth)
  int hard_stops = -1;  ///< arrivals on the stick's stop l_min in the window (bottoming out); -1: not known
  double height_m = 0.0;
  EnergyComparison energy;
  double hover_rms_error_m = 0.0;
  double hover_time_s = 0.0;
  LatencySummary latency;
  bool emulated = true;              ///< energy from the emulator's truth; false: from the vehicle's telemetry
  /// On the emulator with telemetry: the telemetry's joules over the same bounce window, relative to the truth's.
  std::optional<double> telemetry_vs_truth_j;
  /// The battery (pm.vbat) when the vehicle reports it: at rest before take-off, lowest under load, at the end.
  std::optional<double> battery_rest_v;
  std::optional<double> battery_min_loaded_v;
  std::optional<double> battery_end_v;
  /// How the landing ended (landing_meter.hpp); nullopt: the vehicle did not come to rest in time.
  std::optional<LandingOutcome> landing;
};

/// The lines `pogo mission` prints ("PogoDrone emulated flight: ..."), each ending in a newline.
std::string format_flight_summary(const FlightSummary& s);

}  // namespace pogo::report
