#pragma once
// Arithmetic on stamps that come from other processes: no stamp may make it undefined.

#include <cmath>
#include <cstdint>
#include <limits>

#include "pogo/graph/ids.hpp"

namespace pogo::graph {

/// a - b [ns], saturated at the int64 limits.
inline std::int64_t diff_ns(StampNs a, StampNs b) {
  std::int64_t d = 0;
  if (__builtin_sub_overflow(a, b, &d)) {
    return a > b ? std::numeric_limits<std::int64_t>::max() : std::numeric_limits<std::int64_t>::min();
  }
  return d;
}

/// Seconds to nanoseconds, rounded.
inline std::int64_t to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

}  // namespace pogo::graph
