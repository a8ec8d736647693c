#include "pogo/clock/clock_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pogo::clock {
namespace {

std::string line(const char* format, auto... args) {
  char b[256];
  std::snprintf(b, sizeof(b), format, args...);
  return b;
}

}  // namespace

ClockTable clock_table(const std::map<std::pair<std::string, std::string>, graph::ClockOffset>& latest, double max_offset_s) {
  ClockTable t;
  const double bound_ms = 1e3 * max_offset_s;
  int between = 0, beyond = 0, same = 0, same_apart = 0;
  double same_max_ms = 0.0;
  t.rows = line("%-20s %-20s %12s %12s  %s\n", "service", "its measure of", "offset ms", "+- ms", "");
  for (const auto& [key, o] : latest) {
    const double offset_ms = 1e-6 * static_cast<double>(o.offset_ns);
    const bool out = !o.same_host && std::abs(offset_ms) > bound_ms;
    if (o.same_host) {
      ++same;
      same_max_ms = std::max(same_max_ms, std::abs(offset_ms));
      if (std::abs(offset_ms) > bound_ms) ++same_apart;
    } else {
      ++between;
      if (out) ++beyond;
    }
    t.rows += line("%-20s %-20s %+12.3f %12.3f  %s%s\n", key.first.c_str(), key.second.c_str(), offset_ms,
                   0.5e-6 * static_cast<double>(o.round_trip_ns), o.same_host ? "same host (exact)" : "measured by exchange",
                   out ? "  BEYOND THE BOUND" : (o.same_host && std::abs(offset_ms) > bound_ms ? "  apart on one host" : ""));
  }
  if (beyond > 0) {
    t.summary = line("%d of %d offsets between hosts beyond %g ms: synchronise the hosts' clocks (chrony, PTP)", beyond, between, bound_ms);
    t.exit_code = 1;
  } else if (between > 0) {
    t.summary = line("all %d offsets between hosts within %g ms", between, bound_ms);
  } else {
    t.summary = "no offsets between hosts (every service measured runs on one host)";
  }
  if (same > 0) {
    t.summary += same_apart == 0
                     ? line("; %d between processes of one host, exact, none beyond %g ms", same, bound_ms)
                     : line("; %d between processes of one host, exact, %d of them beyond %g ms (up to %.1f ms: their clocks "
                            "started either side of a step of the host's clock; the services compare stamps through these "
                            "offsets, restart them to align them)",
                            same, same_apart, bound_ms, same_max_ms);
  }
  return t;
}

}  // namespace pogo::clock
