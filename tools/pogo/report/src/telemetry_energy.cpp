#include "pogo/report/telemetry_energy.hpp"

#include <cmath>
#include <stdexcept>

namespace pogo::report {

TelemetryEnergy::TelemetryEnergy(const crazyflie::ThrustCurve& curve, const model::RotorPowerParams& power, double max_gap_s)
    : curve_(curve), meter_(power), max_gap_ns_(static_cast<std::int64_t>(max_gap_s * 1e9)) {
  if (!(max_gap_s > 0.0 && max_gap_s <= 10.0)) throw std::invalid_argument("TelemetryEnergy: max_gap_s must be in (0, 10] s");
}

void TelemetryEnergy::add(const graph::RadioTelemetry& t) {
  if (!t.has_motors) {  // a vehicle that logs no motors: no energy to read from it (not zero)
    ++without_motors_;
    return;
  }
  if (last_ns_ && t.stamp_ns <= *last_ns_) {
    ++out_of_order_;
    return;
  }
  if (last_ns_) {
    const std::int64_t dt = t.stamp_ns - *last_ns_;
    if (dt > max_gap_ns_) {
      ++gaps_;
    } else {
      meter_.add(forces_n_, 1e-9 * static_cast<double>(dt));  // the previous PWM, held until now
    }
  } else {
    first_ns_ = t.stamp_ns;
  }
  for (int i = 0; i < 4; ++i) forces_n_[i] = curve_.motor_thrust_n(t.motor_pwm[static_cast<std::size_t>(i)]);
  last_ns_ = t.stamp_ns;
}

EnergyReading TelemetryEnergy::reading() const {
  return EnergyReading{last_ns_ ? 1e-9 * static_cast<double>(*last_ns_ - first_ns_) : 0.0, meter_.sum_ns(), meter_.norm_ns(),
                       meter_.joules()};
}

}  // namespace pogo::report
