#pragma once
// `pogo identify`'s analysis, pure: recorded flights in, the plant's quantities with their intervals out, and per
// flight and per bounce what the fit made of it. The command (tools/pogo/identify_command.cpp) reads the recordings
// and writes the files.

#include <optional>
#include <string>
#include <vector>

#include "pogo/identify/flight_series.hpp"
#include "pogo/identify/output_error_fit.hpp"
#include "pogo/model/params.hpp"

namespace pogo::identify {

struct FlightAccount {
  std::string name;
  int poses = 0;
  int commands = 0;
  int telemetry = 0;
  int windows = 0;
  int bounces = 0;
  bool exposure_from_source = true;
  std::optional<LinkDelay> link_delay;  ///< nullopt without telemetry
};

/// One bounce as measured and as re-simulated with the identified quantities.
struct BounceAccount {
  std::size_t flight = 0;
  double contact_t_s = 0.0;        ///< its lowest pose
  double apex_before_m = 0.0;      ///< the highest pose of its piece before the contact
  double apex_after_measured_m = 0.0;
  double apex_after_simulated_m = 0.0;
  double lowest_measured_m = 0.0;
  double lowest_simulated_m = 0.0;  ///< at the poses
  bool hard_stop = false;          ///< the re-simulation reached the stop
  double rms_m = 0.0;              ///< of its piece
};

/// A quantity no fit gives, said as what the flights show of it.
struct Statement {
  std::string key;
  std::string text;
};

struct Identification {
  FitResult fit;
  std::vector<FlightAccount> flights;
  std::vector<BounceAccount> bounces;
  std::vector<Statement> not_identified;  ///< quantities the model has that the flights do not give, and why
  bool telemetry = true;                  ///< every flight had motor telemetry
  /// Without telemetry the fitted lag is the motors' and the link's together [s]; nullopt with telemetry.
  std::optional<double> lag_with_link_s;
};

/// Identifies from `flights` (at least one), starting from and falling back to `prior` (the plant file the lab
/// assumes). Throws std::invalid_argument when no flight has a piece to fit.
Identification identify(const std::vector<FlightSeries>& flights, const model::QuadParams& prior);

}  // namespace pogo::identify
