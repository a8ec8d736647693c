#pragma once
// The force the motors were told to make, as a function of time: each command holds from its stamp plus the link's
// delay until the next. With telemetry, a command's force is what its motors' PWMs give through the thrust curve
// (the firmware's attitude terms, idle floor and rounding included) and the delay is measured; without, it is the
// command's thrust at its stamp, and the link's delay is folded into the motors' lag.

#include <optional>
#include <vector>

#include "pogo/identify/flight_series.hpp"

namespace pogo::identify {

struct LinkDelay {
  double delay_s = 0.0;  ///< command stamp to the motors taking it
  double rms_n = 0.0;    ///< the base thrust's misfit at that delay
  int changes = 0;       ///< telemetry samples that saw a new command (what the delay rests on)
};

/// The delay, on a 0.25 ms grid over 0..60 ms, at which the commands best explain the telemetry's base thrust; nullopt
/// without telemetry or with fewer than 10 samples that saw a change of command.
std::optional<LinkDelay> estimate_link_delay(const FlightSeries& s);

class ThrustInput {
 public:
  /// Commands at t_s (ascending) asking for force_n, taken delay_s later.
  ThrustInput(std::vector<double> t_s, std::vector<double> force_n, double delay_s);
  /// The command in force at t [N, in the thrust curve's terms]; 0 before the first.
  double at(double t_s) const;
  /// The next time after t at which the input changes (infinity: none).
  double next_change_after(double t_s) const;
  double delay_s() const { return delay_s_; }

 private:
  std::vector<double> t_s_;
  std::vector<double> force_n_;
  double delay_s_;
};

/// The flight's input at this link delay: with telemetry, each command's force is the median of its motors' forces
/// over the telemetry samples taken while it was in force (the command's thrust where none was).
ThrustInput make_thrust_input(const FlightSeries& s, double delay_s);

}  // namespace pogo::identify
