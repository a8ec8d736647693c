#pragma once
// A vehicle's log timestamps (24 bits of milliseconds since its boot, in every log data packet) brought onto this
// process's clock, so that each telemetry sample carries when the vehicle sampled it rather than when the bridge
// happened to read it: two blocks read in one sweep (or in one burst of ACKs) had one stamp, and the older block's PWM
// was held a period too long in the energy integrals.
//
// The offset is the smallest receipt delay seen (a block is never received before it is made), allowed to grow by
// kDriftAllowance of the time passed, so that a vehicle clock slower than this one (crystals differ by tens of ppm; an
// emulator behind real time by more) is followed, while a block read late by a few periods moves it by microseconds.
// The stamps increase while the receipts come in order: a block that sets a new smallest delay is stamped at its
// receipt, any other at the previous mapping plus the allowance, later than the block before it; blocks read at once
// that each set a new smallest delay (a connection's first, received late) go a nanosecond apart. So a stamp is never
// later than its receipt but by those nanoseconds. Pure: the receipt time is passed in.

#include <cstdint>
#include <optional>

#include "pogo/graph/samples.hpp"

namespace pogo::radio_bridge {

class LogClock {
 public:
  static constexpr double kDriftAllowance = 1e-2;
  static constexpr std::uint32_t kTimestampModulo = 1u << 24;  ///< the log timestamp's range, in ms (4.66 h)

  /// The block made at vehicle time `timestamp_ms` and received at `receipt_ns`, on this process's clock.
  graph::StampNs stamp(std::uint32_t timestamp_ms, graph::StampNs receipt_ns);
  /// Forgets the vehicle's clock (a new connection: the vehicle may have rebooted).
  void reset();

 private:
  std::optional<std::uint32_t> last_ms_;
  std::int64_t wraps_ = 0;
  std::optional<std::int64_t> min_delay_ns_;
  graph::StampNs last_receipt_ns_ = 0;
  std::optional<graph::StampNs> last_stamp_ns_;
};

}  // namespace pogo::radio_bridge
