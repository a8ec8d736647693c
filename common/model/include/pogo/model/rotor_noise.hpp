#pragma once
// Seeded noise sources of the paper's section V: each rotor force is multiplied by (1 + sigma N(0,1)),
// and the ground force is tilted by an angle drawn from N(0, sigma_ground^2).
//
// std::mt19937_64 is specified bit-for-bit by the standard; the normal variates come from our own
// polar Box-Muller so that results do not depend on the standard library's distribution code.

#include <cstdint>
#include <random>

namespace pogo::model {

class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double standard_normal();
  double uniform01();  ///< in [0, 1)

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// Applies the relative rotor-force error and the [0, max] limits to one commanded force.
double noisy_rotor_force(double command_n, double sigma, double max_n, GaussianSource& rng);

/// The ground-force direction error G ~ N(0, sigma^2) of one touchdown, limited to +-60 degrees.
double ground_angle(double sigma_rad, GaussianSource& rng);

/// First-order lag with exact discretisation over dt (time constant 0 = no lag).
double lag(double current, double target, double time_constant_s, double dt_s);

/// What the motors produce this step for the commanded forces: each through noisy_rotor_force() and
/// then the first-order lag, in rotor order (so the noise draws are in a fixed order).
template <class Forces>
void produce_rotor_forces(Forces& produced_n, const Forces& command_n, double sigma, double max_n,
                          double time_constant_s, double dt_s, GaussianSource& rng) {
  for (int i = 0; i < produced_n.size(); ++i) {
    produced_n[i] = lag(produced_n[i], noisy_rotor_force(command_n[i], sigma, max_n, rng), time_constant_s, dt_s);
  }
}

}  // namespace pogo::model
