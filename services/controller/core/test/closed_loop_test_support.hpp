#pragma once
// Shared by the closed-loop tests: the project's plant flown through a stand-in for the firmware's side of the
// legacy interface, with the shipped vehicle parameters.

#include "pogo/config/param_file.hpp"
#include "pogo/control/geometric_controller.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/model/rotor_allocation.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::controller::test {

inline sim::QuadStudy shipped_study() {
  return sim::load_quad_study(config::ParamFile::load(sim::params_dir() / "crazyflie21_pogo.yaml"));
}

// What the firmware does with a legacy setpoint: integrate the yaw rate into its heading setpoint, apply
// roll and pitch about that heading, and close the attitude loop (its Lee controller, the study's gains).
class FirmwareStandIn {
 public:
  FirmwareStandIn(const sim::QuadStudy& study, double heading_rad)
      : attitude_(study.gains, study.vehicle.mass_kg, study.vehicle.inertia_kgm2, study.vehicle.gravity_mps2),
        allocation_(model::quad_allocation(study.vehicle)),
        heading_sp_rad_(heading_rad) {}

  Eigen::Vector4d rotors(const model::RigidState& s, const graph::ControlCommand& c, double dt_s) {
    if (c.kind == graph::CommandKind::kStop || c.kind == graph::CommandKind::kEmergencyStop) return Eigen::Vector4d::Zero();
    heading_sp_rad_ += c.yaw_rate_radps * dt_s;
    const Eigen::Matrix3d rd = (Eigen::AngleAxisd(heading_sp_rad_, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(c.pitch_rad, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(c.roll_rad, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
    const control::AttitudeWrench w = attitude_.attitude(s, rd, c.thrust_n);
    Eigen::Vector4d wrench;
    wrench << w.thrust_n, w.torque_nm;
    return allocation_.attitude_priority(wrench);
  }

 private:
  control::GeometricController attitude_;
  model::RotorAllocation<4> allocation_;
  double heading_sp_rad_;
};

}  // namespace pogo::controller::test
