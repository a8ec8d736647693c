#pragma once
// Seeded noise sources of the paper's section V: each rotor force is multiplied by (1 + sigma N(0,1)),
// and the ground force is tilted by an angle drawn from N(0, sigma_ground^2).
//
// std::mt19937_64 is specified bit-for-bit by the standard; the normal variates come from our own
// polar Box-Muller so that results do not depend on the standard library's distribution code.

#include <algorithm>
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

/// One relative rotor-force error factor, 1 + sigma N(0,1).
inline double rotor_error_factor(double sigma, GaussianSource& rng) { return 1.0 + sigma * rng.standard_normal(); }

/// Applies the relative rotor-force error and the [0, max] limits to one commanded force.
double noisy_rotor_force(double command_n, double sigma, double max_n, GaussianSource& rng);

/// The ground-force direction error G ~ N(0, sigma^2) of one touchdown, limited to +-60 degrees.
double ground_angle(double sigma_rad, GaussianSource& rng);

/// First-order lag with exact discretisation over dt (time constant 0 = no lag).
double lag(double current, double target, double time_constant_s, double dt_s);

/// What the motors produce, step by step, for the commanded forces: each force times its relative error
/// (1 + sigma N(0,1)), limited to [0, max], then through the first-order lag. The errors are drawn once per
/// interval_s, in rotor order, and held over it (at most one draw per step): the noise a run sees is then the
/// same at any step that divides the interval, where a draw per step would give half the noise power at dt/2
/// and keep a step-halving check from ever converging. With the study's 1 ms at dt = 1 ms: one draw per step.
template <int N>
class HeldRotorNoise {
 public:
  HeldRotorNoise(double sigma, double interval_s) : sigma_(sigma), interval_s_(interval_s) {}
  /// The next step starts a new interval (after a reset of the plant).
  void restart() { held_s_ = kNever; }
  template <class Forces>
  void produce(Forces& produced_n, const Forces& command_n, double max_n, double time_constant_s, double dt_s,
               GaussianSource& rng) {
    // Within a billionth of the interval counts as reached, so sums of dt that round short still draw.
    if (sigma_ > 0.0 && held_s_ >= interval_s_ * (1.0 - 1e-9)) {
      for (int i = 0; i < N; ++i) factor_[i] = rotor_error_factor(sigma_, rng);
      held_s_ = 0.0;
    }
    for (int i = 0; i < N; ++i) {
      const double f = sigma_ > 0.0 ? command_n[i] * factor_[i] : command_n[i];
      produced_n[i] = lag(produced_n[i], std::clamp(f, 0.0, max_n), time_constant_s, dt_s);
    }
    held_s_ += dt_s;
  }

 private:
  static constexpr double kNever = 1e300;
  double sigma_;
  double interval_s_;
  double held_s_ = kNever;
  double factor_[N] = {};
};

}  // namespace pogo::model
