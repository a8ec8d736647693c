#pragma once
// Flights made with the 3-D plant for the identifier's tests: a level vehicle under a 60 Hz vertical controller that
// holds a height, drops from it at a low thrust, and climbs back after each bounce, its commands taken by the motors
// `link_delay_s` after their stamp, its poses sampled at 60 Hz with Gaussian noise. What the tests recover is the
// plant's own parameters, through the model the identifier fits.

#include <cmath>
#include <random>

#include "pogo/identify/flight_series.hpp"
#include "pogo/model/quad_plant.hpp"

namespace pogo::identify::test {

struct SyntheticFlight {
  double duration_s = 30.0;
  double hover_m = 0.25;
  double low_hover_m = 0.11;   ///< every other drop from here: a bounce that does not reach the stop
  double link_delay_s = 0.002;
  double pose_noise_m = 0.0002;
  double descend_thrust_n = 0.0326;
  std::uint64_t seed = 7;
};

inline FlightSeries fly(const model::QuadParams& plant, const SyntheticFlight& f) {
  model::QuadPlant quad(plant, model::Integrator::kRk4, f.seed);
  model::RigidState s0;
  s0.position_m = Eigen::Vector3d(0.0, 0.0, f.hover_m);
  quad.reset(s0);
  std::mt19937_64 rng(f.seed);
  std::normal_distribution<double> noise(0.0, f.pose_noise_m);
  FlightSeries out;
  out.name = "synthetic";
  out.vehicle_id = 1;
  const double weight = plant.mass_kg * plant.gravity_mps2;
  enum { kHold, kDrop, kClimb } mode = kHold;
  double mode_since = 0.0;
  double asked = weight;       // the command in force at the motors
  double pending = weight;     // the latest command, not yet taken
  double pending_at = 0.0;
  double previous_z = f.hover_m;
  int drops = 0;
  double hold_m = f.hover_m;
  const int steps = static_cast<int>(f.duration_s * 1000.0);
  for (int i = 0; i <= steps; ++i) {
    const double t = i * 1e-3;
    if (i % 50 == 0 || (i % 50 == 17) || (i % 50 == 33)) {  // 60 Hz on a 1 ms grid: 0, 17, 33 ms of each 50
      const model::RigidState x = quad.state();
      const double z = x.position_m.z() + noise(rng);
      out.pose_t_s.push_back(t);
      out.position_m.push_back(Eigen::Vector3d(0.0, 0.0, z));
      out.up_cosine.push_back((x.attitude * Eigen::Vector3d::UnitZ()).z());
      const double v = x.velocity_mps.z();
      double thrust = weight;
      if (mode == kHold) {
        thrust = weight + plant.mass_kg * (8.0 * (hold_m - z) - 5.0 * v);
        if (t - mode_since > 0.8) {
          mode = kDrop;
          mode_since = t;
          ++drops;
        }
      } else if (mode == kDrop) {
        thrust = f.descend_thrust_n;
        if (v > 0.0 && t - mode_since > 0.05) { mode = kClimb; mode_since = t; }
      } else {
        thrust = 1.35 * weight;
        if (z > hold_m - 0.03 || v < 0.0) {
          mode = kHold;
          mode_since = t;
          hold_m = drops % 2 == 0 ? f.hover_m : f.low_hover_m;
        }
      }
      thrust = std::clamp(thrust, 0.0, 0.4);
      out.command_t_s.push_back(t);
      out.command_thrust_n.push_back(thrust);
      pending = thrust;
      pending_at = t + f.link_delay_s;
      previous_z = z;
    }
    if (t + 1e-9 >= pending_at) asked = pending;
    if (i == steps) break;
    quad.step(Eigen::Vector4d::Constant(asked / 4.0), 1e-3);
  }
  (void)previous_z;
  return out;
}

}  // namespace pogo::identify::test
