#pragma once
// Energy from the vehicle itself: each motor's PWM in pogo/radio/telemetry through the measured thrust curve to its
// force, then the same three meters the simulator and the emulator's truth use (control::EnergyMeter: eq. 7, the
// norm metric, the rotor power model's joules). A sample's PWM is held until the next sample, as the firmware holds
// its motors between stabilizer ticks; a gap longer than max_gap_s (a lost link) is not integrated and is counted.
// For a lab flight, where there is no emulator truth.

#include <array>
#include <cstdint>
#include <optional>

#include "pogo/control/energy_meter.hpp"
#include "pogo/crazyflie/thrust_curve.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/report/flight_summary.hpp"

namespace pogo::report {

class TelemetryEnergy {
 public:
  /// Throws std::invalid_argument for a bad power model or a max_gap_s not in (0, 10].
  TelemetryEnergy(const crazyflie::ThrustCurve& curve, const model::RotorPowerParams& power, double max_gap_s = 0.1);

  /// The next sample of one vehicle, in stamp order (an older or repeated stamp is ignored and counted, as is a sample
  /// of a vehicle that logs no motors).
  void add(const graph::RadioTelemetry& t);

  /// The meters so far, at the newest sample.
  EnergyReading reading() const;
  Eigen::Vector4d forces_n() const { return forces_n_; }  ///< what the newest sample's PWM makes
  std::uint64_t gaps() const { return gaps_; }
  std::uint64_t out_of_order() const { return out_of_order_; }
  std::uint64_t without_motors() const { return without_motors_; }

 private:
  crazyflie::ThrustCurve curve_;
  control::EnergyMeter meter_;
  std::int64_t max_gap_ns_;
  std::optional<std::int64_t> last_ns_;
  std::int64_t first_ns_ = 0;
  Eigen::Vector4d forces_n_ = Eigen::Vector4d::Zero();
  std::uint64_t gaps_ = 0;
  std::uint64_t out_of_order_ = 0;
  std::uint64_t without_motors_ = 0;
};

}  // namespace pogo::report
