#pragma once
// The DDS deadline of a reader (a period in which every instance that has had a sample must have a new
// one), counted by the project instead of by Fast DDS. Fast DDS 2.9 re-arms a timer on its event thread
// for every sample a deadline-carrying endpoint writes or reads, which wakes one more thread per hop: the
// latency benchmark measured a raw one hop at 110-140 us p50 with the deadline QoS and 53-65 us without.
// Here misses are settled arithmetically whenever the owner asks or a sample arrives, with no timer.
// Pure: times are passed in (a monotonic clock, nanoseconds).

#include <array>
#include <cstdint>
#include <map>

namespace pogo::dds {

class DeadlineMonitor {
 public:
  /// The DDS instance handle of a sample (its key hash; all zero for an unkeyed topic).
  using Instance = std::array<std::uint8_t, 16>;

  /// period_ns 0: no deadline, nothing is ever missed. Throws std::invalid_argument when negative.
  explicit DeadlineMonitor(std::int64_t period_ns = 0);

  std::int64_t period_ns() const { return period_ns_; }

  /// A sample of `instance` was taken at now_ns: the periods it ended are counted, a new one starts.
  void on_sample(const Instance& instance, std::int64_t now_ns);

  /// Misses since construction up to now_ns: per instance, one for every whole period that ended
  /// without a sample since its first one (as DDS's requested_deadline_missed total_count).
  std::uint64_t misses(std::int64_t now_ns);

 private:
  void settle(std::int64_t& due_ns, std::int64_t now_ns);

  std::int64_t period_ns_;
  std::map<Instance, std::int64_t> due_ns_;  ///< per instance, when its current period ends
  std::uint64_t misses_ = 0;
};

}  // namespace pogo::dds
