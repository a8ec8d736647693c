#include "pogo/model/quad_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pogo/model/integrators.hpp"
#include "pogo/model/rotor_allocation.hpp"

namespace pogo::model {
namespace {

constexpr int kMaxEventsPerStep = 8;
constexpr double kCrashCosine = 0.05;

Eigen::Quaterniond quat(const auto& seg) { return Eigen::Quaterniond(seg[0], seg[1], seg[2], seg[3]).normalized(); }

Eigen::Vector4d quat_rate(const auto& seg, const Eigen::Vector3d& w) {
  const Eigen::Quaterniond q(seg[0], seg[1], seg[2], seg[3]);
  const Eigen::Quaterniond d = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  return 0.5 * Eigen::Vector4d(d.w(), d.x(), d.y(), d.z());
}

template <class V>
V normalized_quat(V x, int at) {
  x.template segment<4>(at).normalize();
  return x;
}

const Eigen::Vector3d kLateral(1.0, 1.0, 0.0);  // diag(1, 1, 0) of the parallel-axis term

}  // namespace

QuadPlant::QuadPlant(const QuadParams& params, Integrator integrator, std::uint64_t seed)
    : p_(params), integrator_(integrator), rng_(seed), rotor_noise_(p_.noise.rotor_sigma, p_.noise.rotor_interval_s) {
  p_.validate();
  inertia_ = p_.inertia_kgm2.asDiagonal();
  inertia_inv_ = p_.inertia_kgm2.cwiseInverse().asDiagonal();
  mix_ = quad_allocation(p_).mixing();
  RigidState s;
  s.position_m.z() = 1.0;
  reset(s);
}

void QuadPlant::reset(const RigidState& s) {
  if (!s.position_m.allFinite() || !s.velocity_mps.allFinite() || !s.attitude.coeffs().allFinite() ||
      !s.angular_velocity_radps.allFinite() || s.attitude.norm() < 1e-9) {
    throw std::invalid_argument("QuadPlant::reset: state must be finite with a non-zero quaternion");
  }
  const Eigen::Quaterniond q = s.attitude.normalized();
  const double b3z = (q * Eigen::Vector3d::UnitZ()).z();
  if (s.position_m.z() <= 0.0 || s.position_m.z() - p_.pogo.rest_length_m * std::max(b3z, 0.0) < 0.0) {
    throw std::invalid_argument("QuadPlant::reset: the vehicle must start in the air (foot above z = 0)");
  }
  flight_ << s.position_m, s.velocity_mps, q.w(), q.x(), q.y(), q.z(), s.angular_velocity_radps, p_.pogo.rest_length_m;
  in_contact_ = false;
  crashed_ = false;
  rotors_.setZero();
  rotor_noise_.restart();
  touchdowns_ = 0;
  touchdown_speed_mps_ = 0.0;
  stop_speed_mps_ = 0.0;
  hard_stops_ = 0;
  contact_ = QuadContact{};
  contact_.spring_length_m = p_.pogo.rest_length_m;
}

void QuadPlant::place(const RigidState& s) {
  if (in_contact_ || crashed_) throw std::logic_error("QuadPlant::place: only a vehicle in flight can be moved");
  const int touchdowns = touchdowns_, hard_stops = hard_stops_;
  const double touchdown_speed = touchdown_speed_mps_, stop_speed = stop_speed_mps_;
  const Rotors rotors = rotors_;
  const HeldRotorNoise<4> noise = rotor_noise_;
  reset(s);
  touchdowns_ = touchdowns;
  hard_stops_ = hard_stops;
  touchdown_speed_mps_ = touchdown_speed;
  stop_speed_mps_ = stop_speed;
  rotors_ = rotors;
  rotor_noise_ = noise;
}

QuadPlant::Input QuadPlant::input_of(const Rotors& rotors_n) const {
  const Eigen::Vector4d wrench = mix_ * rotors_n;
  double speeds = 0.0;
  if (!p_.rotor_drag_kgprad.isZero()) {
    for (int i = 0; i < 4; ++i) speeds += std::sqrt(std::max(rotors_n[i], 0.0) / p_.thrust_coefficient_npradps2);
  }
  return Input{wrench[0], wrench.tail<3>(), speeds};
}

Eigen::Vector3d QuadPlant::drag_n(const Eigen::Quaterniond& q, const Eigen::Vector3d& velocity_mps, const Input& u) const {
  if (u.rotor_speed_sum_radps == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d body = q.conjugate() * velocity_mps;
  return q * (-u.rotor_speed_sum_radps * p_.rotor_drag_kgprad.cwiseProduct(body));
}

QuadPlant::Flight QuadPlant::flight_rate(const Flight& s, const Input& u) const {
  const Eigen::Quaterniond q = quat(s.segment<4>(6));
  const Eigen::Vector3d w = s.segment<3>(10);
  const double relax = p_.pogo.free_spring_relaxation_s();
  Flight d;
  d.segment<3>(0) = s.segment<3>(3);
  d.segment<3>(3) = (u.thrust_n / p_.mass_kg) * (q * Eigen::Vector3d::UnitZ()) - p_.gravity_mps2 * Eigen::Vector3d::UnitZ() +
                    drag_n(q, s.segment<3>(3), u) / p_.mass_kg;
  d.segment<4>(6) = quat_rate(s.segment<4>(6), w);
  d.segment<3>(10) = inertia_inv_ * (u.torque_nm - w.cross(inertia_ * w));
  d[13] = -(s[13] - p_.pogo.rest_length_m) / relax;
  return d;
}

double QuadPlant::axial_push(const Contact& c) const { return spring_force(c) * std::cos(ground_angle_rad_); }

double QuadPlant::spring_force(const Contact& c) const {
  return -p_.pogo.spring_k_npm * (c[7] - p_.pogo.rest_length_m) - p_.pogo.damping_nspm * c[8];
}

Eigen::Vector3d QuadPlant::lateral_ground_force(const Eigen::Vector3d& b3, double spring_n) const {
  if (ground_angle_rad_ == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d n = ground_tilt_dir_ - ground_tilt_dir_.dot(b3) * b3;
  const double norm = n.norm();
  if (norm < 1e-9) return Eigen::Vector3d::Zero();
  return (spring_n * std::sin(ground_angle_rad_) / norm) * n;
}

QuadPlant::Contact QuadPlant::contact_rate(const Contact& c, const Input& u) const {
  const double m = p_.mass_kg;
  const Eigen::Quaterniond q = quat(c.segment<4>(0));
  const Eigen::Vector3d w = c.segment<3>(4);
  const double length = c[7];
  const double rate = c[8];
  const Eigen::Vector3d b3 = q * Eigen::Vector3d::UnitZ();
  const double fs = spring_force(c);
  // The body's velocity about the pinned foot, for the drag (zero without it).
  const Eigen::Vector3d drag = drag_n(q, rate * b3 + length * (q * w).cross(b3), u);
  double length_acc = length * (w.x() * w.x() + w.y() * w.y()) +
                      (u.thrust_n + fs * std::cos(ground_angle_rad_) - m * p_.gravity_mps2 * b3.z() + drag.dot(b3)) / m;
  if (length <= p_.pogo.min_length_m && rate <= 0.0 && length_acc < 0.0) length_acc = 0.0;
  const Eigen::Vector3d inertia_diag = p_.inertia_kgm2 + m * length * length * kLateral;
  const Eigen::Vector3d inertia_rate = 2.0 * m * length * rate * kLateral;
  const Eigen::Vector3d external_world = -m * p_.gravity_mps2 * Eigen::Vector3d::UnitZ() + lateral_ground_force(b3, fs) + drag;
  const Eigen::Vector3d moment = u.torque_nm + length * Eigen::Vector3d::UnitZ().cross(q.conjugate() * external_world);
  const Eigen::Vector3d w_dot = (moment - inertia_rate.cwiseProduct(w) - w.cross(inertia_diag.cwiseProduct(w)))
                                    .cwiseQuotient(inertia_diag);
  Contact d;
  d.segment<4>(0) = quat_rate(c.segment<4>(0), w);
  d.segment<3>(4) = w_dot;
  d[7] = rate;
  d[8] = length_acc;
  return d;
}

Eigen::Vector3d QuadPlant::ground_force(const Contact& c, const Input& u) const {
  const Contact d = contact_rate(c, u);
  const Eigen::Quaterniond q = quat(c.segment<4>(0));
  const Eigen::Vector3d b3 = q * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d w = q * Eigen::Vector3d(c.segment<3>(4));
  const Eigen::Vector3d a = q * Eigen::Vector3d(d.segment<3>(4));
  const double length = c[7];
  const double rate = c[8];
  const Eigen::Vector3d acc =
      d[8] * b3 + 2.0 * rate * w.cross(b3) + length * a.cross(b3) + length * w.cross(w.cross(b3));
  const Eigen::Vector3d drag = drag_n(q, rate * b3 + length * w.cross(b3), u);
  return p_.mass_kg * acc - u.thrust_n * b3 - drag + p_.mass_kg * p_.gravity_mps2 * Eigen::Vector3d::UnitZ();
}

QuadPlant::Flight QuadPlant::flight_from_contact(const Contact& c) const {
  const Eigen::Quaterniond q = quat(c.segment<4>(0));
  const Eigen::Vector3d b3 = q * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d w_world = q * Eigen::Vector3d(c.segment<3>(4));
  Flight s;
  s.segment<3>(0) = foot_m_ + c[7] * b3;
  s.segment<3>(3) = c[8] * b3 + c[7] * w_world.cross(b3);
  s.segment<4>(6) = c.segment<4>(0);
  s.segment<3>(10) = c.segment<3>(4);
  s[13] = c[7];
  return s;
}

QuadPlant::Contact QuadPlant::pinned(const Flight& s, double length) const {
  // No slip: the foot stops dead. Angular momentum about the foot is conserved through the impulse;
  // the velocity along the stick is kept and taken up by the spring.
  const double m = p_.mass_kg;
  const Eigen::Quaterniond q = quat(s.segment<4>(6));
  const Eigen::Vector3d v = s.segment<3>(3);
  const Eigen::Vector3d inertia_diag = p_.inertia_kgm2 + m * length * length * kLateral;
  const Eigen::Vector3d momentum = inertia_.diagonal().cwiseProduct(Eigen::Vector3d(s.segment<3>(10))) +
                                   m * length * Eigen::Vector3d::UnitZ().cross(q.conjugate() * v);
  Contact c;
  c.segment<4>(0) = s.segment<4>(6);
  c.segment<3>(4) = momentum.cwiseQuotient(inertia_diag);
  c[7] = length;
  c[8] = v.dot(q * Eigen::Vector3d::UnitZ());
  return c;
}

bool QuadPlant::enter_contact(const Flight& s, const Input& u) {
  const Eigen::Quaterniond q = quat(s.segment<4>(6));
  const Eigen::Vector3d b3 = q * Eigen::Vector3d::UnitZ();
  if (b3.z() <= kCrashCosine) {
    flight_ = s;
    crashed_ = true;
    return true;
  }
  const double length = std::clamp(s[2] / b3.z(), p_.pogo.min_length_m, p_.pogo.rest_length_m);
  foot_m_ = s.segment<3>(0) - length * b3;
  foot_m_.z() = 0.0;
  contact_state_ = pinned(s, length);
  ground_angle_rad_ = ground_angle(p_.noise.ground_sigma_rad, rng_);
  if (ground_angle_rad_ != 0.0) {
    const double heading = 2.0 * M_PI * rng_.uniform01();
    ground_tilt_dir_ = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  }
  if (axial_push(contact_state_) <= 0.0 || ground_force(contact_state_, u).z() <= 0.0) {
    // A contact that could only pull does not pin the foot: the massless foot slides along the
    // ground, its free length following the surface, and the body stays in flight.
    flight_ = s;
    flight_[13] = length;
    return false;
  }
  in_contact_ = true;
  ++touchdowns_;
  touchdown_speed_mps_ = -s[5];
  return true;
}

void QuadPlant::advance_flight(double h, const Input& u) {
  const auto rate = [&](const Flight& s) { return flight_rate(s, u); };
  const auto go = [&](double dt) { return normalized_quat(integrate(integrator_, flight_, dt, rate), 6); };
  const auto axis_up = [&](const Flight& s) { return (quat(s.segment<4>(6)) * Eigen::Vector3d::UnitZ()).z(); };
  // Only the sign is used (locate_crossing): above its spring length the foot is in the air whatever the attitude.
  const auto foot_height = [&](const Flight& s) {
    return s[2] > s[13] ? s[2] - s[13] : s[2] - s[13] * std::max(axis_up(s), 0.0);
  };
  const auto body_height = [&](const Flight& s) { return s[2]; };
  // A foot that starts the step on the ground (just after a lift-off, say) and moves down touches at once.
  const auto sinking = [&] { return foot_height(go(1e-6)) < foot_height(flight_); };
  if (foot_height(flight_) <= 0.0 && axis_up(flight_) > 0.0 && sinking() && enter_contact(flight_, u)) return;
  double used = 0.0;
  const FlightOutcome outcome = advance_flight_state(flight_, h, used, go, foot_height, body_height);
  remaining_ -= used;
  if (outcome == FlightOutcome::kTouchdown) enter_contact(Flight(flight_), u);
  if (outcome == FlightOutcome::kCrash) crashed_ = true;
}

void QuadPlant::advance_contact(double h, const Input& u) {
  const auto rate = [&](const Contact& c) { return contact_rate(c, u); };
  const auto go = [&](double dt) { return normalized_quat(integrate(integrator_, contact_state_, dt, rate), 0); };
  // Each event function is positive while the contact lasts as it is.
  const auto push = [&](const Contact& c) { return axial_push(c); };
  const auto ground = [&](const Contact& c) { return ground_force(c, u).z(); };
  const auto upright = [&](const Contact& c) { return (quat(c.segment<4>(0)) * Eigen::Vector3d::UnitZ()).z() - kCrashCosine; };
  double used = 0.0;
  const ContactOutcome outcome =
      advance_contact_state(contact_state_, h, used, 7, p_.pogo, go, push, ground, upright, stop_speed_mps_);
  remaining_ -= used;
  if (outcome == ContactOutcome::kStopped) ++hard_stops_;
  if (outcome == ContactOutcome::kLiftOff || outcome == ContactOutcome::kCrash) {
    flight_ = flight_from_contact(contact_state_);
    in_contact_ = false;
    crashed_ = outcome == ContactOutcome::kCrash;
  }
}

void QuadPlant::step(const Rotors& command_n, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("QuadPlant::step: dt_s must be positive");
  if (!command_n.allFinite()) throw std::invalid_argument("QuadPlant::step: rotor commands must be finite");
  if (crashed_) {
    rotors_.setZero();  // a crashed vehicle's motors are cut
    update_contact_report(Input{0.0, Eigen::Vector3d::Zero(), 0.0});
    return;
  }
  // The real force (thrust_scale times the command) goes through the noise, the limit and the lag.
  const Rotors real_n = p_.thrust_scale * command_n;
  rotor_noise_.produce(rotors_, real_n, p_.rotor_force_max_n, p_.motor_time_constant_s, dt_s, rng_);
  const Input u = input_of(rotors_);
  remaining_ = dt_s;
  for (int events = 0; remaining_ > 0.0 && !crashed_ && events <= kMaxEventsPerStep; ++events) {
    if (in_contact_) {
      advance_contact(remaining_, u);
    } else {
      advance_flight(remaining_, u);
    }
  }
  if (crashed_) {
    in_contact_ = false;
    flight_.segment<3>(3).setZero();
    flight_.segment<3>(10).setZero();
    rotors_.setZero();
  }
  update_contact_report(u);
}

void QuadPlant::apply_impulse(const Eigen::Vector3d& delta_v_mps, const Eigen::Vector3d& delta_w_radps) {
  if (!delta_v_mps.allFinite() || !delta_w_radps.allFinite()) {
    throw std::invalid_argument("QuadPlant::apply_impulse: the velocity changes must be finite");
  }
  if (crashed_) return;
  const Input u = input_of(rotors_);
  if (in_contact_) {
    Flight free = flight_from_contact(contact_state_);
    free.segment<3>(3) += delta_v_mps;
    free.segment<3>(10) += delta_w_radps;
    const Contact held = pinned(free, contact_state_[7]);
    // The foot's share of the push, as a linear impulse on the body: the ground may only push up.
    const double foot_impulse_z = p_.mass_kg * (flight_from_contact(held)[5] - free[5]);
    if (foot_impulse_z >= -1e-12 && axial_push(held) > 0.0 && ground_force(held, u).z() > 0.0) {
      contact_state_ = held;
    } else {
      flight_ = free;
      in_contact_ = false;
    }
  } else {
    flight_.segment<3>(3) += delta_v_mps;
    flight_.segment<3>(10) += delta_w_radps;
  }
  update_contact_report(u);
}

void QuadPlant::update_contact_report(const Input& u) {
  contact_.in_contact = in_contact_;
  if (in_contact_) {
    contact_.spring_length_m = contact_state_[7];
    contact_.spring_force_n = spring_force(contact_state_);
    contact_.ground_force_n = ground_force(contact_state_, u);
    contact_.foot_m = foot_m_;
  } else {
    contact_.spring_length_m = flight_[13];
    contact_.spring_force_n = 0.0;
    contact_.ground_force_n.setZero();
  }
  if (u.rotor_speed_sum_radps == 0.0) {  // no drag modelled (or rotors stopped): skip the state's conversion
    contact_.drag_n.setZero();
  } else {
    const RigidState s = state();
    contact_.drag_n = drag_n(s.attitude, s.velocity_mps, u);
  }
}

Eigen::Vector3d QuadPlant::specific_force_mps2(const RigidState& now) const {
  const Eigen::Matrix3d to_body = now.attitude.conjugate().toRotationMatrix();
  return to_body * ((contact_.ground_force_n + contact_.drag_n) / p_.mass_kg) + Eigen::Vector3d(0.0, 0.0, rotors_.sum() / p_.mass_kg);
}

RigidState QuadPlant::state() const {
  const Flight s = in_contact_ ? flight_from_contact(contact_state_) : flight_;
  RigidState out;
  out.position_m = s.segment<3>(0);
  out.velocity_mps = s.segment<3>(3);
  out.attitude = quat(s.segment<4>(6));
  out.angular_velocity_radps = s.segment<3>(10);
  return out;
}

}  // namespace pogo::model
