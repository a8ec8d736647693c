#include "pogo/crazyflie/felt_touchdown.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pogo::crazyflie {

FeltTouchdown::FeltTouchdown(double impact_g) : impact_g_(impact_g) {
  if (!(std::isfinite(impact_g) && impact_g > 1.0)) {
    throw std::invalid_argument("impact_g must be above 1 g (acc.z at rest), got " + std::to_string(impact_g));
  }
}

void FeltTouchdown::arm(std::int64_t from_ns) {
  from_ns_ = from_ns;
  felt_g_.reset();
}

void FeltTouchdown::disarm() {
  from_ns_.reset();
  felt_g_.reset();
}

bool FeltTouchdown::on_sample(double acc_z_g, std::int64_t now_ns) {
  if (felt_g_) return true;
  if (!from_ns_ || !std::isfinite(acc_z_g)) return false;
  if (static_cast<double>(now_ns - *from_ns_) < kSettleS * 1e9) return false;
  if (acc_z_g < impact_g_) return false;
  felt_g_ = acc_z_g;
  return true;
}

}  // namespace pogo::crazyflie
