#include "pogo/model/rotor_allocation.hpp"

#include <cmath>

namespace pogo::model {

RotorAllocation<2> planar_allocation(const PlanarParams& p) {
  Eigen::Matrix2d mix;
  mix << 1.0, 1.0, -p.rotor_arm_m, p.rotor_arm_m;
  return RotorAllocation<2>(mix, p.rotor_force_max_n);
}

RotorAllocation<4> quad_allocation(const QuadParams& p) {
  const double d = p.arm_length_m / std::sqrt(2.0);
  const double k = p.thrust_to_torque_m;
  Eigen::Matrix4d mix;
  mix << 1.0, 1.0, 1.0, 1.0,  //
      -d, -d, d, d,           // tau_x = sum y_i f_i
      -d, d, d, -d,           // tau_y = -sum x_i f_i
      -k, k, -k, k;           // tau_z: M1, M3 turn counter-clockwise, their drag turns the body clockwise
  return RotorAllocation<4>(mix, p.rotor_force_max_n);
}

}  // namespace pogo::model
