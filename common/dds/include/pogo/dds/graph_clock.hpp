#pragma once
// The graph's clock, read only by service mains (cores are handed stamps): CLOCK_REALTIME in ns, so
// that every process on the host, the middleware's source timestamps and the recordings agree.
#include <cstdint>
#include <ctime>

namespace pogo::dds {

inline std::int64_t graph_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace pogo::dds
