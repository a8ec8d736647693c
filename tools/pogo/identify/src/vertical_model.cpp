#include "pogo/identify/vertical_model.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pogo/model/integrators.hpp"

namespace pogo::identify {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("VerticalParams: ") + field + " " + what);
}

using State3 = Eigen::Vector3d;  // flight: z, v, F; contact: L, L', F

// The lag of the motors, settled from t0 - 5 tau on the piecewise-constant input (exact for each piece).
double settled_force(const VerticalParams& p, const ThrustInput& u, double t0) {
  const double target0 = std::min(p.thrust_scale * u.at(t0), 4.0 * p.rotor_force_max_n);
  if (p.motor_time_constant_s <= 0.0) return target0;
  double t = t0 - 5.0 * p.motor_time_constant_s;
  double f = std::min(p.thrust_scale * u.at(t), 4.0 * p.rotor_force_max_n);
  while (t < t0) {
    const double next = std::min(u.next_change_after(t), t0);
    const double target = std::min(p.thrust_scale * u.at(t), 4.0 * p.rotor_force_max_n);
    f = target + (f - target) * std::exp(-(next - t) / p.motor_time_constant_s);
    t = next;
  }
  return f;
}

}  // namespace

VerticalParams VerticalParams::of(const model::QuadParams& q) {
  VerticalParams p;
  p.mass_kg = q.mass_kg;
  p.gravity_mps2 = q.gravity_mps2;
  p.thrust_scale = q.thrust_scale;
  p.motor_time_constant_s = q.motor_time_constant_s;
  p.drag_z_kgprad = q.rotor_drag_kgprad.z();
  p.thrust_coefficient_npradps2 = q.thrust_coefficient_npradps2;
  p.rotor_force_max_n = q.rotor_force_max_n;
  p.pogo = q.pogo;
  return p;
}

void VerticalParams::validate() const {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  require(pos(mass_kg), "mass_kg", "must be positive");
  require(pos(gravity_mps2), "gravity_mps2", "must be positive");
  require(pos(thrust_scale), "thrust_scale", "must be positive");
  require(nonneg(motor_time_constant_s), "motor_time_constant_s", "must be >= 0");
  require(std::isfinite(drag_z_kgprad), "drag_z_kgprad", "must be finite");  // the fit may try below 0
  require(pos(thrust_coefficient_npradps2), "thrust_coefficient_npradps2", "must be positive");
  require(pos(rotor_force_max_n), "rotor_force_max_n", "must be positive");
  pogo.validate();
}

VerticalTrace simulate_vertical(const VerticalParams& p, const ThrustInput& u, const UpCosine& up, double t0_s,
                                VerticalState start, const std::vector<double>& sample_t_s, double step_s) {
  p.validate();
  if (!(step_s > 0.0)) throw std::invalid_argument("simulate_vertical: step_s must be positive");
  const double m = p.mass_kg;
  const double g = p.gravity_mps2;
  const double f_max = 4.0 * p.rotor_force_max_n;
  const double tau = p.motor_time_constant_s;
  const model::PogoParams& pogo = p.pogo;

  VerticalTrace out;
  out.min_length_reached_m = pogo.rest_length_m;
  out.z_m.reserve(sample_t_s.size());
  out.force_n.reserve(sample_t_s.size());
  out.in_contact.reserve(sample_t_s.size());

  bool contact = false;
  State3 s(start.z_m, start.v_mps, start.force_n >= 0.0 ? start.force_n : settled_force(p, u, t0_s));
  double t = t0_s;
  std::size_t next_sample = 0;
  while (next_sample < sample_t_s.size() && sample_t_s[next_sample] < t0_s) ++next_sample;  // before the start: none
  for (std::size_t i = 0; i < next_sample; ++i) {
    out.z_m.push_back(std::numeric_limits<double>::quiet_NaN());
    out.force_n.push_back(std::numeric_limits<double>::quiet_NaN());
    out.in_contact.push_back(false);
  }
  const auto record = [&](double c) {
    out.z_m.push_back(contact ? c * s[0] : s[0]);
    out.force_n.push_back(s[2]);
    out.in_contact.push_back(contact);
  };
  double stop_speed = 0.0;
  // A foot grazing the floor can touch down and lift off again within a picosecond, over and over: past a few
  // events without the clock moving, the contact is held for the step (the plants bound events per step likewise).
  int events_here = 0;
  double events_at = t;
  while (next_sample < sample_t_s.size()) {
    if (t > events_at + 1e-7) {
      events_at = t;
      events_here = 0;
    }
    const bool chattering = events_here > 16;
    const double c = std::clamp(up(t), 0.2, 1.0);
    const double target = std::min(p.thrust_scale * u.at(t), f_max);
    if (tau <= 0.0) s[2] = target;
    const double end = std::min({t + step_s, u.next_change_after(t), sample_t_s[next_sample]});
    double h = end - t;
    if (h <= 0.0) {  // at a sample time (or a change exactly now)
      if (sample_t_s[next_sample] <= t) {
        record(c);
        ++next_sample;
        continue;
      }
      h = std::min(step_s, sample_t_s[next_sample] - t);
    }
    // As the plants' motors (pogo/model/rotor_noise.hpp): the lag advanced over the step, its force then held.
    const double force_before = s[2];
    if (tau > 0.0) s[2] = target + (force_before - target) * std::exp(-h / tau);
    const auto force_rate = [](double) { return 0.0; };
    double used = 0.0;
    if (!contact) {
      const auto rate = [&](const State3& x) {
        const double f = std::max(x[2], 0.0);
        const double drag = p.drag_z_kgprad * 2.0 * std::sqrt(f / p.thrust_coefficient_npradps2) * c * c * x[1];
        return State3(x[1], (c * f - drag) / m - g, force_rate(x[2]));
      };
      const auto go = [&](double dt) { return model::integrate(model::Integrator::kRk4, s, dt, rate); };
      const auto foot = [&](const State3& x) { return x[0] - c * pogo.rest_length_m; };
      const auto never = [](const State3&) { return 1.0; };
      // A foot still short of its rest length from the last lift-off that comes down again is in contact at once.
      const bool falling_on_foot = foot(s) <= 0.0 && s[1] < 0.0;
      if (falling_on_foot) used = 0.0;
      if (chattering) {
        contact = true;
        s = State3(std::clamp(s[0] / c, pogo.min_length_m, pogo.rest_length_m), std::min(s[1] / c, 0.0), s[2]);
        continue;
      }
      if (falling_on_foot || model::advance_flight_state(s, h, used, go, foot, never) == model::FlightOutcome::kTouchdown) {
        contact = true;
        ++out.touchdowns;
        out.touchdown_t_s.push_back(t + used);
        s = State3(std::clamp(s[0] / c, pogo.min_length_m, pogo.rest_length_m), s[1] / c, s[2]);
      }
    } else {
      const auto spring = [&](const State3& x) { return -pogo.spring_k_npm * (x[0] - pogo.rest_length_m) - pogo.damping_nspm * x[1]; };
      const auto rate = [&](const State3& x) { return State3(x[1], (x[2] + spring(x)) / m - g * c, force_rate(x[2])); };
      const auto go = [&](double dt) { return model::integrate(model::Integrator::kRk4, s, dt, rate); };
      const auto upright = [](const State3&) { return 1.0; };
      const auto held = [](const State3&) { return 1.0; };
      const model::ContactOutcome outcome =
          chattering ? model::advance_contact_state(s, h, used, 0, pogo, go, held, held, upright, stop_speed)
                     : model::advance_contact_state(s, h, used, 0, pogo, go, spring, spring, upright, stop_speed);
      out.min_length_reached_m = std::min(out.min_length_reached_m, s[0]);
      if (outcome == model::ContactOutcome::kStopped) ++out.hard_stops;
      if (outcome == model::ContactOutcome::kLiftOff) {
        contact = false;
        out.liftoff_t_s.push_back(t + used);
        s = State3(c * s[0], c * s[1], s[2]);
      }
    }
    if (tau > 0.0 && used < h) s[2] = target + (force_before - target) * std::exp(-used / tau);  // cut by an event
    if (used < h) ++events_here;
    t += used;
  }
  return out;
}

}  // namespace pogo::identify
