#pragma once
// What happened to the poses. Every pose lands in exactly one of the first ten counters; the last two
// count events among them.

#include <cstdint>

namespace pogo::estimator {

struct Counters {
  std::uint64_t fused = 0;          ///< poses fused into the estimate
  std::uint64_t initialised = 0;    ///< started from a pose: the first one, or the first after kInvalid
  std::uint64_t reinitialised = 0;  ///< restarted from a pose after reinit_after_rejections - 1 gated ones
  std::uint64_t gated = 0;          ///< rejected by the NIS gate
  std::uint64_t tracking_lost = 0;  ///< tracking_valid = false
  std::uint64_t frozen = 0;         ///< bit-identical to the last measured pose: a stalled mocap stream
  std::uint64_t non_finite = 0;     ///< a NaN or infinity in the position, attitude or mean error
  std::uint64_t non_unit = 0;       ///< attitude norm further than quaternion_norm_tolerance from 1
  std::uint64_t repeated = 0;       ///< same stamp as the previous pose (a resent frame): ignored
  std::uint64_t out_of_order = 0;   ///< stamp before the previous pose's: ignored
  std::uint64_t refused = 0;        ///< a vehicle beyond max_vehicles

  std::uint64_t impacts = 0;       ///< fused poses that passed the gate only under the impact hypothesis
  std::uint64_t clock_resets = 0;  ///< reinit_after_rejections out-of-order stamps in a row: the stamps'
                                   ///< clock stepped back, so the filter restarted on it (that pose is
                                   ///< counted by what happened to it next)

  std::uint64_t poses() const {
    return fused + initialised + reinitialised + gated + tracking_lost + frozen + non_finite + non_unit + repeated +
           out_of_order + refused;
  }
  Counters& operator+=(const Counters& o);
  bool operator==(const Counters&) const = default;
};

}  // namespace pogo::estimator
