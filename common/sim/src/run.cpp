#include "pogo/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pogo/control/energy_meter.hpp"
#include "pogo/model/notebook_plant.hpp"
#include "pogo/model/planar_plant.hpp"
#include "pogo/model/quad_plant.hpp"

namespace pogo::sim {
namespace {

long step_count(const Scenario& s) {
  const double n = std::round(s.t_final_s / s.dt_s);
  if (!(n >= 1.0) || n > 1e9) throw std::invalid_argument("scenario: t_final_s / dt_s must give 1 to 1e9 steps");
  return static_cast<long>(n);
}

// Shared bookkeeping of both loops: energy, compression, the series.
template <class Plant>
struct Tally {
  control::EnergyMeter energy;
  double min_length_m;
  explicit Tally(double rest_length_m) : min_length_m(rest_length_m) {}
  void add(const Plant& plant, double dt_s) {
    energy.add(plant.rotor_forces_n(), dt_s);
    if (plant.contact().in_contact) min_length_m = std::min(min_length_m, plant.contact().spring_length_m);
  }
  void finish(RunResult& r, const Plant& plant, double rest_length_m) const {
    r.energy_sum_newton_s = energy.sum_ns();
    r.energy_norm_newton_s = energy.norm_ns();
    r.touchdowns = plant.touchdowns();
    r.hard_stops = plant.hard_stops();
    r.max_compression_m = rest_length_m - min_length_m;
    r.crashed = plant.crashed();
  }
};

template <class Plant>
RunResult planar_loop(Plant& plant, const PlanarStudy& study, const RunOptions& o) {
  const Scenario& sc = study.scenario;
  model::PlanarState s0;
  s0.x_m = sc.start_m.x();
  s0.z_m = sc.start_m.z();
  plant.reset(s0);
  control::PlanarBounceHoverController controller(study.gains, study.bhc, study.vehicle, o.contact);
  const bool bounce = o.mode == Mode::kBounce;
  const long n = step_count(sc);
  const double rest = study.vehicle.pogo.rest_length_m;
  Tally<Plant> tally(rest);
  RunResult r;
  r.rotors = 2;
  if (o.record) r.series.reserve(static_cast<std::size_t>(n / std::max(o.record_every, 1) + 1));
  for (long k = 0; k < n; ++k) {
    const control::PlanarCommand cmd = controller.update(plant.state(), sc.goal_m.x(), sc.goal_m.z(), bounce);
    plant.step(cmd.rotor_n, sc.dt_s);
    tally.add(plant, sc.dt_s);
    if (o.record && (k % std::max(o.record_every, 1) == 0)) {
      const model::PlanarState s = plant.state();
      Sample x;
      x.t_s = static_cast<double>(k + 1) * sc.dt_s;
      x.position_m = Eigen::Vector3d(s.x_m, 0.0, s.z_m);
      x.rpy_rad = Eigen::Vector3d(0.0, -s.theta_rad, 0.0);  // b3 = (-sin theta, cos theta) is a pitch of -theta
      x.phase = cmd.phase;
      x.contact = plant.contact().in_contact;
      x.spring_length_m = plant.contact().spring_length_m;
      x.spring_force_n = plant.contact().spring_force_n;
      x.rotor_n = {plant.rotor_forces_n()[0], plant.rotor_forces_n()[1], 0.0, 0.0};
      r.series.push_back(x);
    }
  }
  tally.finish(r, plant, rest);
  const model::PlanarState end = plant.state();
  r.position_error_m = std::hypot(end.x_m - sc.goal_m.x(), end.z_m - sc.goal_m.z());
  r.bounces = controller.logic().drops();
  r.t_final_s = static_cast<double>(n) * sc.dt_s;
  return r;
}

}  // namespace

RunResult run_planar(const PlanarStudy& study, const RunOptions& options) {
  if (options.contact == control::Variant::kNotebook) {
    model::NotebookPlanarPlant plant(study.vehicle, options.seed);
    return planar_loop(plant, study, options);
  }
  model::PlanarPlant plant(study.vehicle, study.scenario.integrator, options.seed);
  return planar_loop(plant, study, options);
}

RunResult run_quad(const QuadStudy& study, const RunOptions& o) {
  if (o.contact == control::Variant::kNotebook) {
    throw std::invalid_argument("the notebook contact model exists for the planar study only");
  }
  const Scenario& sc = study.scenario;
  model::QuadPlant plant(study.vehicle, sc.integrator, o.seed);
  model::RigidState s0;
  s0.position_m = sc.start_m;
  s0.attitude = Eigen::Quaterniond(control::GeometricController::level(sc.yaw_rad));
  plant.reset(s0);
  control::BounceHoverController controller(study.gains, study.bhc, study.vehicle);
  const bool bounce = o.mode == Mode::kBounce;
  const long n = step_count(sc);
  const double rest = study.vehicle.pogo.rest_length_m;
  Tally<model::QuadPlant> tally(rest);
  RunResult r;
  r.rotors = 4;
  for (long k = 0; k < n; ++k) {
    const control::QuadCommand cmd = controller.update(plant.state(), sc.goal_m, sc.yaw_rad, bounce);
    plant.step(cmd.rotor_n, sc.dt_s);
    tally.add(plant, sc.dt_s);
    if (o.record && (k % std::max(o.record_every, 1) == 0)) {
      const model::RigidState s = plant.state();
      Sample x;
      x.t_s = static_cast<double>(k + 1) * sc.dt_s;
      x.position_m = s.position_m;
      const Eigen::Matrix3d rot = s.attitude.toRotationMatrix();
      x.rpy_rad = Eigen::Vector3d(std::atan2(rot(2, 1), rot(2, 2)), std::asin(std::clamp(-rot(2, 0), -1.0, 1.0)),
                                  std::atan2(rot(1, 0), rot(0, 0)));
      x.phase = cmd.phase;
      x.contact = plant.contact().in_contact;
      x.spring_length_m = plant.contact().spring_length_m;
      x.spring_force_n = plant.contact().spring_force_n;
      const auto& f = plant.rotor_forces_n();
      x.rotor_n = {f[0], f[1], f[2], f[3]};
      r.series.push_back(x);
    }
  }
  tally.finish(r, plant, rest);
  r.position_error_m = (plant.state().position_m - sc.goal_m).norm();
  r.bounces = controller.logic().drops();
  r.t_final_s = static_cast<double>(n) * sc.dt_s;
  return r;
}

}  // namespace pogo::sim
