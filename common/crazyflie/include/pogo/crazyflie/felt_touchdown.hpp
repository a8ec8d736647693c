#pragma once
// The touchdown a Crazyflie's accelerometer feels: in a level descent (thrust below the weight, so acc.z reads under
// 1 g) the foot's impact on the spring drives acc.z well above 1 g. The mocap-free ground rule of the safe level and
// the stale descent, where dead reckoning alone misses a touchdown by some 30 ms after a second of sinking (about
// 3 cm at the 1 m/s of a fall from a bounce's apex: motors off in the air or in the rebound).
//
// acc.z is the firmware's filtered reading (a 2-pole low-pass at 30 Hz in its sensors task, which passes the foot's
// 28 ms contact on the stick's 395 N/m nearly whole, some 8 ms late), logged in the radio bridge's motors block every
// 10 ms: a foot landing at 0.3 m/s reads about 4 g, one at 1 m/s about 10 g, each above 2 g for 25-30 ms, so two
// samples or more cross impact_g. A sample taken within kSettleS of the descent's start is not judged: the filter
// still rings from what came before (a vehicle lost as it rebounds off the spring feels
// that rebound, and stopping it then dropped it from 10 cm).
//
// Pure: time is the caller's clock in ns, each sample judged by when it arrived (a block reaches the radio bridge within a
// few ms of being made; what it gives the controller, a DDS hop later).

#include <cstdint>
#include <optional>

namespace pogo::crazyflie {

class FeltTouchdown {
 public:
  static constexpr double kSettleS = 0.05;

  /// Throws std::invalid_argument unless impact_g is finite and above 1 g (the reading at rest).
  explicit FeltTouchdown(double impact_g);

  /// A level descent began at from_ns: from then on (after kSettleS) an impact is felt. Forgets any earlier one.
  void arm(std::int64_t from_ns);
  void disarm();
  bool armed() const { return from_ns_.has_value(); }

  /// An acc.z reading [g] that arrived at now_ns; true when it is the impact (and from then on, until armed again).
  /// A non-finite reading is ignored.
  bool on_sample(double acc_z_g, std::int64_t now_ns);
  /// The reading that was the impact, if one was felt since the descent began.
  std::optional<double> felt_g() const { return felt_g_; }

 private:
  double impact_g_;
  std::optional<std::int64_t> from_ns_;
  std::optional<double> felt_g_;
};

}  // namespace pogo::crazyflie
