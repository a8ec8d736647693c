#include "pogo/model/rotor_noise.hpp"

#include <algorithm>
#include <cmath>

namespace pogo::model {

double GaussianSource::uniform01() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double GaussianSource::standard_normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * scale;
  has_spare_ = true;
  return u * scale;
}

double noisy_rotor_force(double command_n, double sigma, double max_n, GaussianSource& rng) {
  const double f = sigma > 0.0 ? command_n * rotor_error_factor(sigma, rng) : command_n;
  return std::clamp(f, 0.0, max_n);
}

double ground_angle(double sigma_rad, GaussianSource& rng) {
  if (sigma_rad <= 0.0) return 0.0;
  constexpr double kLimit = M_PI / 3.0;
  return std::clamp(sigma_rad * rng.standard_normal(), -kLimit, kLimit);
}

double lag(double current, double target, double time_constant_s, double dt_s) {
  if (time_constant_s <= 0.0) return target;
  return target + (current - target) * std::exp(-dt_s / time_constant_s);
}

}  // namespace pogo::model
