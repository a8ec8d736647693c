#pragma once
// The plant reduced to what the poses of a vertical flight can tell: the height of the centre of mass under the
// motors' collective force, its lag, the rotors' vertical drag and the pogo stick with its hard stop, with the body's
// tilt taken from the mocap rather than simulated. The 3-D plant (pogo/model/quad_plant.hpp) along its stick with the
// body's rates and the ground's noise left out:
//   flight:  m z'' = c F - m g - K_z (sum_i omega_i) c v,   sum_i omega_i = 2 sqrt(F / k_f)   (c = b3 . e3)
//   contact: m L'' = F + f_s - m g c,  f_s = -k (L - l0) - b L',  z = c L   (until f_s falls to 0: lift-off)
//   stop:    at L = l_min, L' <- -e L'
//   motors:  tau F' = s u(t - d) - F  (F = s u when tau = 0), F at most 4 f_max, advanced per step and held over it
// stepped as the plants are (RK4 at 1 ms, events located in the step by pogo/model/integrators.hpp).

#include <functional>
#include <vector>

#include "pogo/identify/thrust_input.hpp"
#include "pogo/model/params.hpp"

namespace pogo::identify {

struct VerticalParams {
  double mass_kg = 0.033;
  double gravity_mps2 = 9.81;
  double thrust_scale = 1.0;
  double motor_time_constant_s = 0.0;
  double drag_z_kgprad = 0.0;  ///< K_z of the rotor drag [kg/rad]; the fit may try values below 0
  double thrust_coefficient_npradps2 = 1.9e-8;
  double rotor_force_max_n = 0.12;
  model::PogoParams pogo;

  /// The 3-D plant's parameters along its stick.
  static VerticalParams of(const model::QuadParams& q);
  void validate() const;  ///< std::invalid_argument naming the field
};

struct VerticalState {
  double z_m = 0.0;
  double v_mps = 0.0;
  double force_n = 0.0;  ///< the motors' collective force, after their lag
};

/// What a re-simulation gives at each sample time.
struct VerticalTrace {
  std::vector<double> z_m;
  std::vector<double> force_n;
  std::vector<bool> in_contact;
  int touchdowns = 0;
  int hard_stops = 0;
  double min_length_reached_m = 0.0;  ///< the shortest spring seen (its rest length when no contact) [m]
  std::vector<double> touchdown_t_s;
  std::vector<double> liftoff_t_s;
};

/// b3 . e3 of the body at a time (from the mocap's attitudes).
using UpCosine = std::function<double(double t_s)>;

/// Simulates from `start` (in flight) at t0_s and samples at `sample_t_s` (ascending, >= t0_s). The motors' lag starts
/// settled on the input at t0_s - 5 tau unless `start.force_n` is given (>= 0). A body that would go through the
/// floor stays on the stop. Throws std::invalid_argument for invalid parameters.
VerticalTrace simulate_vertical(const VerticalParams& p, const ThrustInput& u, const UpCosine& up, double t0_s,
                                VerticalState start, const std::vector<double>& sample_t_s, double step_s = 1e-3);

}  // namespace pogo::identify
