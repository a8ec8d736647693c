#pragma once
// One flight of `pogo experiment heights`: at one height, a steady hover and then bouncing for the same time. What it
// measured is kept as DIR/flights/<name>.json beside its recording, so an interrupted experiment resumes where it
// stopped (a flight whose JSON exists is not flown again) and the summary is rebuilt from the files.
// Pure: no DDS, no clock; the files are read and written here.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pogo/report/flight_summary.hpp"

namespace pogo::experiment {

struct FlightId {
  double height_m = 0.0;
  int repeat = 1;  ///< 1-based
  /// "h0.30_r1": the base name of the flight's files.
  std::string name() const;
};

/// Every height, each repeated: height by height, repeats in order (a flight at each height before the next repeat
/// would spread the battery's sag over the heights; this keeps a height's repeats together, as the paper flew).
std::vector<FlightId> plan(const std::vector<double>& heights_m, int repeats);

/// Electrical power over a window in bins of bin_s, from the joule meter's readings (t, E) inside it.
class PowerTrace {
 public:
  PowerTrace(double start_s, double bin_s);
  void add(double t_s, double energy_j);
  /// Watts per complete bin, in order.
  std::vector<double> watts() const;
  double bin_s() const { return bin_s_; }

 private:
  double start_s_, bin_s_;
  std::vector<double> bin_start_j_;  ///< the meter at each bin's start (interpolated)
  std::optional<std::pair<double, double>> last_;
};

struct FlightResult {
  FlightId id;
  std::string energy_source;       ///< "truth" or "telemetry"
  double window_s = 0.0;           ///< the hover window and the bounce window
  double hover_j = 0.0;            ///< over the hover window
  double bounce_j = 0.0;           ///< over the bounce window
  double hover_sum_ns = 0.0;       ///< eq. 7
  double bounce_sum_ns = 0.0;
  int bounces = 0;                 ///< drops the controller started in the bounce window
  int touchdowns = -1;             ///< -1: not known (no emulator truth)
  int hard_stops = -1;
  double hover_rms_error_m = 0.0;
  std::optional<double> battery_start_v;  ///< at rest before take-off
  std::optional<double> battery_min_loaded_v;
  std::string recording;           ///< the flight's MCAP, relative to the experiment's folder
  std::optional<report::LandingOutcome> landing;  ///< how its landing ended; nullopt: not at rest in time
  std::vector<double> hover_power_w;   ///< PowerTrace bins over the hover window
  std::vector<double> bounce_power_w;  ///< over the bounce window
  double power_bin_s = 0.1;

  double saving_j() const { return 1.0 - bounce_j / hover_j; }
  double saving_sum() const { return 1.0 - bounce_sum_ns / hover_sum_ns; }
};

/// DIR/flights/<name>.json
std::filesystem::path result_path(const std::filesystem::path& dir, const FlightId& id);
/// Writes atomically (a temporary file renamed), so a killed experiment never leaves half a result.
void save(const std::filesystem::path& dir, const FlightResult& r);
/// The result of a flight already flown, or nullopt when there is none; throws std::runtime_error naming the file
/// for one that cannot be read (a damaged result is not silently flown over).
std::optional<FlightResult> load(const std::filesystem::path& dir, const FlightId& id);

}  // namespace pogo::experiment
