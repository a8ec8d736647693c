#pragma once
// One closed-loop simulation: plant + Bounce-Hover Controller at the plant's step (1 kHz by default),
// with the energy metrics and the bounce statistics. Deterministic for a given seed.

#include <array>
#include <cstdint>
#include <vector>

#include "pogo/control/bounce_hover_controller.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::sim {

enum class Mode { kHover, kBounce };

struct RunOptions {
  Mode mode = Mode::kBounce;
  control::Variant contact = control::Variant::kPaper;  ///< planar only: kNotebook = the authors' simulator
  std::uint64_t seed = 0;
  bool record = false;     ///< keep the time series
  int record_every = 1;    ///< keep every n-th step
};

struct Sample {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw (ZYX); planar: (0, -theta, 0)
  control::Phase phase = control::Phase::kHover;
  bool contact = false;
  double spring_length_m = 0.0;
  double spring_force_n = 0.0;
  std::array<double, 4> rotor_n{};  ///< planar: the first two
};

struct RunResult {
  double energy_sum_newton_s = 0.0;   ///< paper eq. 7
  double energy_norm_newton_s = 0.0;  ///< the authors' simulator's metric
  int bounces = 0;              ///< drops started by the BHC
  int touchdowns = 0;
  int hard_stops = 0;
  double max_compression_m = 0.0;
  double position_error_m = 0.0;  ///< |r - r_d| at the end
  bool crashed = false;
  double t_final_s = 0.0;
  int rotors = 2;
  std::vector<Sample> series;
};

RunResult run_planar(const PlanarStudy& study, const RunOptions& options);
RunResult run_quad(const QuadStudy& study, const RunOptions& options);

}  // namespace pogo::sim
