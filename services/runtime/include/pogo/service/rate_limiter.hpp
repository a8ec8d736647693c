#pragma once
// Logging that cannot flood: a service that refuses a stream of bad samples says so once a second,
// with how many it held back.

#include <cstdint>

namespace pogo::service {

/// Lets one message of a kind through per period and counts the rest, so a flood of bad samples is
/// logged (with how many were held back) without flooding the log. Time is passed in.
class RateLimiter {
 public:
  explicit RateLimiter(std::int64_t period_ns = 1'000'000'000) : period_ns_(period_ns) {}

  /// True when a message may be logged now; suppressed() then tells how many were held back before it.
  bool allow(std::int64_t now_ns) {
    if (logged_ && now_ns - last_ns_ < period_ns_) {
      ++pending_;
      return false;
    }
    logged_ = true;
    last_ns_ = now_ns;
    suppressed_ = pending_;
    pending_ = 0;
    return true;
  }
  std::uint64_t suppressed() const { return suppressed_; }

 private:
  std::int64_t period_ns_;
  bool logged_ = false;
  std::int64_t last_ns_ = 0;
  std::uint64_t pending_ = 0;
  std::uint64_t suppressed_ = 0;
};

}  // namespace pogo::service
