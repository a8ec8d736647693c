#pragma once
// The graph's clock, read only by service and tool mains (cores are handed stamps): nanoseconds on the host's
// CLOCK_REALTIME as read when the process started, advanced by CLOCK_MONOTONIC since. So within a process it never
// steps: an NTP step of the host clock mid-flight does not make every duration a service measures (a watchdog, a
// sample's age on arrival) jump, and a process's stamps stay ordered. Across processes the stamps agree to within the
// hosts' clock offsets, which every service measures (pogo/clock/offset, services/runtime clock_sync.hpp); a host step
// shows there and in host_step_ns(). CLOCK_MONOTONIC runs at CLOCK_REALTIME's rate (NTP slews both), so a process's
// clock does not drift from its host's beyond what a step leaves.
#include <cstdint>
#include <ctime>

namespace pogo::dds {

inline std::int64_t read_clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

/// CLOCK_REALTIME minus CLOCK_MONOTONIC at the first call in this process (a function-local static: the first reading
/// of the graph clock, in whichever thread, fixes it).
inline std::int64_t graph_clock_anchor_ns() {
  static const std::int64_t anchor = read_clock_ns(CLOCK_REALTIME) - read_clock_ns(CLOCK_MONOTONIC);
  return anchor;
}

inline std::int64_t graph_now_ns() { return read_clock_ns(CLOCK_MONOTONIC) + graph_clock_anchor_ns(); }

/// How far the host's CLOCK_REALTIME has stepped away from this process's clock since it started (0 on a host whose
/// clock only slews).
inline std::int64_t host_step_ns() { return read_clock_ns(CLOCK_REALTIME) - graph_now_ns(); }

}  // namespace pogo::dds
