#pragma once
// What the Crazyflie 2.1's firmware makes of its accelerometer (the BMI088 at 1 kHz): the reading clipped at the
// range the firmware sets (+-24 g), then a 2-pole Butterworth low-pass at 30 Hz per axis (the firmware's sensors task,
// ACCEL_LPF_CUTOFF_FREQ), in g. So acc.x/y/z lag a sharp impact as the firmware's do: the foot's 28 ms contact on
// the spring (about 18 Hz) passes nearly whole, its peak some 8 ms late (crazyflie/felt_touchdown.hpp acts on it).
//
// The filter: the analogue Butterworth prototype by the bilinear transform, prewarped to the cutoff, in direct form II.

#include <array>

#include <Eigen/Core>

namespace pogo::emulator {

class Accelerometer {
 public:
  static constexpr double kSampleHz = 1000.0;
  static constexpr double kCutoffHz = 30.0;
  static constexpr double kRangeG = 24.0;

  /// Starts settled at `at_rest_g` (a vehicle at rest, level: (0, 0, 1)).
  explicit Accelerometer(double gravity_mps2, const Eigen::Vector3d& at_rest_g = Eigen::Vector3d::UnitZ());

  /// One 1 kHz sample of the specific force in the body frame [m/s^2]; returns the filtered reading [g].
  const Eigen::Vector3d& sample(const Eigen::Vector3d& specific_force_mps2);
  const Eigen::Vector3d& reading_g() const { return out_g_; }

 private:
  double gravity_mps2_;
  double b0_, b1_, b2_, a1_, a2_;
  std::array<Eigen::Vector3d, 2> w_;  // the filter's delay line: w[n-1], w[n-2]
  Eigen::Vector3d out_g_;
};

}  // namespace pogo::emulator
