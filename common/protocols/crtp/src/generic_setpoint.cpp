#include "pogo/crtp/generic_setpoint.hpp"

#include "fields.hpp"

namespace pogo::crtp {

namespace detail {

template <class Io>
void describe(Io&, StopSetpoint&) {}

template <class Io>
void describe(Io& io, VelocityWorldSetpoint& m) {
  io.f32(m.vx_mps, "vx_mps");
  io.f32(m.vy_mps, "vy_mps");
  io.f32(m.vz_mps, "vz_mps");
  io.f32(m.yaw_rate_dps, "yaw_rate_dps");
}

template <class Io>
void describe(Io& io, ZDistanceSetpoint& m) {
  io.f32(m.roll_deg, "roll_deg");
  io.f32(m.pitch_deg, "pitch_deg");
  io.f32(m.yaw_rate_dps, "yaw_rate_dps");
  io.f32(m.z_m, "z_m");
}

template <class Io>
void describe(Io& io, HoverSetpoint& m) {
  io.f32(m.vx_body_mps, "vx_body_mps");
  io.f32(m.vy_body_mps, "vy_body_mps");
  io.f32(m.yaw_rate_dps, "yaw_rate_dps");
  io.f32(m.z_m, "z_m");
}

template <class Io>
void describe(Io& io, FullStateSetpoint& m) {
  i16x3(io, m.position_m, kMilliPerUnit, "position_m");
  i16x3(io, m.velocity_mps, kMilliPerUnit, "velocity_mps");
  i16x3(io, m.acceleration_mps2, kMilliPerUnit, "acceleration_mps2");
  io.quat_packed(m.attitude, "attitude");
  i16x3(io, m.rate_radps, kMilliPerUnit, "rate_radps");
}

template <class Io>
void describe(Io& io, PositionSetpoint& m) {
  io.f32(m.x_m, "x_m");
  io.f32(m.y_m, "y_m");
  io.f32(m.z_m, "z_m");
  io.f32(m.yaw_deg, "yaw_deg");
}

template <class Io>
void describe(Io& io, NotifySetpointStop& m) {
  io.u32(m.remain_valid_ms);
}

}  // namespace detail

POGO_CRTP_MESSAGE(StopSetpoint);
POGO_CRTP_MESSAGE(VelocityWorldSetpoint);
POGO_CRTP_MESSAGE(ZDistanceSetpoint);
POGO_CRTP_MESSAGE(HoverSetpoint);
POGO_CRTP_MESSAGE(FullStateSetpoint);
POGO_CRTP_MESSAGE(PositionSetpoint);
POGO_CRTP_MESSAGE(NotifySetpointStop);

}  // namespace pogo::crtp
