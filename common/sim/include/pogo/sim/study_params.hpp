#pragma once
// Loading a simulation set-up (vehicle, pogo, noise, controller, BHC, scenario) from a YAML file under
// deploy/params/. Every key is required; unknown keys, negative or non-finite values are errors that
// name the key and the file (pogo::config::ParamError).

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

#include "pogo/config/param_file.hpp"
#include "pogo/control/bounce_hover_logic.hpp"
#include "pogo/control/geometric_controller.hpp"
#include "pogo/control/planar_controller.hpp"
#include "pogo/model/params.hpp"

namespace pogo::sim {

struct Scenario {
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_m = Eigen::Vector3d::Zero();  ///< r_d (planar: y = 0)
  double yaw_rad = 0.0;                              ///< psi_d (3-D only)
  double t_final_s = 18.0;
  double dt_s = 0.001;
  model::Integrator integrator = model::Integrator::kEuler;
};

struct PlanarStudy {
  model::PlanarParams vehicle;
  control::PlanarGains gains;
  control::BounceHoverParams bhc;
  Scenario scenario;
};

struct QuadStudy {
  model::QuadParams vehicle;
  control::GeometricGains gains;
  control::BounceHoverParams bhc;
  Scenario scenario;
};

PlanarStudy load_planar_study(const config::ParamFile& file);
QuadStudy load_quad_study(const config::ParamFile& file);

/// The YAML text of a 3-D plant file that load_quad_study reads back to `study`: the keys it reads, no others, in the
/// sections and order of deploy/params/crazyflie21_pogo.yaml, each number in the shortest form that reads back to the
/// same double. bhc's rest and minimum lengths are the pogo stick's (the loader copies them), so they are not written.
/// `comments` maps "section.key" (or a section's name, for its header line) to a one-line text written after the value
/// as "  # text". Throws std::invalid_argument for a non-finite value, a comment on a key that is not written, or a
/// comment with a line break. The values are not otherwise checked: load_quad_study does that.
std::string write_quad_study(const QuadStudy& study, const std::map<std::string, std::string>& comments = {});

/// The folder of the shipped parameter files: $POGO_PARAMS_DIR if set, else the source tree's deploy/params.
std::filesystem::path params_dir();

}  // namespace pogo::sim
