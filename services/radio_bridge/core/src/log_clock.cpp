#include "pogo/radio_bridge/log_clock.hpp"

#include <algorithm>

namespace pogo::radio_bridge {

void LogClock::reset() {
  last_ms_.reset();
  last_stamp_ns_.reset();
  wraps_ = 0;
  min_delay_ns_.reset();
}

graph::StampNs LogClock::stamp(std::uint32_t timestamp_ms, graph::StampNs receipt_ns) {
  timestamp_ms %= kTimestampModulo;
  if (last_ms_ && timestamp_ms < *last_ms_) {
    // Back by more than half the range: the 24 bits wrapped. Back by less: not this vehicle's clock any more (a reboot
    // the connection did not see): start over.
    if (*last_ms_ - timestamp_ms > kTimestampModulo / 2) {
      ++wraps_;
    } else {
      reset();
    }
  }
  last_ms_ = timestamp_ms;
  const std::int64_t vehicle_ns = (wraps_ * static_cast<std::int64_t>(kTimestampModulo) + timestamp_ms) * 1'000'000;
  const std::int64_t delay_ns = receipt_ns - vehicle_ns;
  if (!min_delay_ns_) {
    min_delay_ns_ = delay_ns;
  } else {
    const auto allowance = static_cast<std::int64_t>(kDriftAllowance * static_cast<double>(std::max<std::int64_t>(0, receipt_ns - last_receipt_ns_)));
    min_delay_ns_ = std::min(delay_ns, *min_delay_ns_ + allowance);
  }
  last_receipt_ns_ = receipt_ns;
  // A block setting a new smallest delay is stamped at its receipt; several such read at once (a connection's first,
  // received late) would share it, and the consumers drop a stamp that is not newer: a nanosecond apart instead.
  const graph::StampNs stamp = std::max(vehicle_ns + *min_delay_ns_, last_stamp_ns_ ? *last_stamp_ns_ + 1 : graph::StampNs{0});
  last_stamp_ns_ = stamp;
  return stamp;
}

}  // namespace pogo::radio_bridge
