#include "pogo/crtp/commander.hpp"

#include <algorithm>

#include "fields.hpp"

namespace pogo::crtp {

namespace detail {

template <class Io>
void describe(Io& io, RpytSetpoint& m) {
  io.f32(m.roll_deg, "roll_deg");
  io.f32(m.pitch_deg, "pitch_deg", -1.0f);
  io.f32(m.yaw_rate_dps, "yaw_rate_dps");
  io.u16_of(m.thrust, kRpytMaxThrust, "thrust");
}

}  // namespace detail

std::uint16_t ThrustLock::apply(float thrust) {
  if (thrust == 0.0f) locked_ = false;
  // Negated comparison so that a NaN from a hand-built setpoint also gives no thrust.
  if (locked_ || !(thrust >= kRpytMinThrust)) return 0;
  return static_cast<std::uint16_t>(std::min(thrust, kRpytMaxThrust));
}

POGO_CRTP_MESSAGE(RpytSetpoint);

}  // namespace pogo::crtp
