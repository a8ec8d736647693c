#pragma once
// The two energy metrics, integrated over the rotor forces actually produced:
//   energy_sum  = integral of sum_i f_i dt     (paper eq. 7)  [N s]
//   energy_norm = integral of ||f|| dt         (what the authors' simulator computes) [N s]

namespace pogo::control {

class EnergyMeter {
 public:
  template <class Forces>
  void add(const Forces& rotor_forces_n, double dt_s) {
    sum_ns_ += rotor_forces_n.sum() * dt_s;
    norm_ns_ += rotor_forces_n.norm() * dt_s;
  }
  double sum_ns() const { return sum_ns_; }
  double norm_ns() const { return norm_ns_; }

 private:
  double sum_ns_ = 0.0;
  double norm_ns_ = 0.0;
};

}  // namespace pogo::control
