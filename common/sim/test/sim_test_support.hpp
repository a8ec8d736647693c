#pragma once
// Shared fixtures: the shipped parameter files, loaded as the tools load them.

#include "pogo/config/param_file.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::test {

inline sim::PlanarStudy planar_study() {
  return sim::load_planar_study(config::ParamFile::load(sim::params_dir() / "planar_study.yaml"));
}

inline sim::QuadStudy quad_study() {
  return sim::load_quad_study(config::ParamFile::load(sim::params_dir() / "crazyflie21_pogo.yaml"));
}

/// The study vehicle without noise: for tests of the deterministic physics.
inline model::PlanarParams quiet_planar() {
  model::PlanarParams p = planar_study().vehicle;
  p.noise = model::NoiseParams{};
  return p;
}

inline model::QuadParams quiet_quad() {
  model::QuadParams p = quad_study().vehicle;
  p.noise = model::NoiseParams{};
  return p;
}

}  // namespace pogo::test
