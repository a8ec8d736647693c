#pragma once
// Every service measures the clock of every other service against its own (pogo/clock/probe, pogo/clock/echo) and
// publishes what it measured (pogo/clock/offset). The exchange runs in a thread of its own, woken by the probes and
// echoes as they arrive: a probe answered only at the service's next wake (up to its watchdog period later) would put
// that wait on one leg of the round trip and half of it into the offset. The estimates reach the service's own thread
// through take(), which the service calls at every wake: it stamps them with that wake's time, publishes them and
// returns them, so a core fed with them sees exactly what was published (and recorded) at the same instant, and a
// replay can feed them again in the same place.
//
// An offset beyond the warning bound is logged as a warning and put in the service's status as an error at once, and
// again every 10 s while it lasts; a step of the host's clock (pogo/dds graph_clock.hpp: this process's clock does not
// follow it) is logged once per step, checked as the estimates come (about once a second).

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <spdlog/spdlog.h>
#include <string>
#include <thread>
#include <vector>

#include "pogo/dds/participant.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/service/clock_offsets.hpp"
#include "pogo/service/rate_limiter.hpp"

namespace pogo::service {

class StatusReporter;

class ClockSync {
 public:
  /// Probes once every kProbePeriodNs, and kQuickProbes times at kQuickPeriodNs first, so that a service that has just
  /// started knows its peers' offsets within a second of discovering them (no faster: under the loopback guard's
  /// tracer, every service probing at 10 Hz at once stalled a service for 3 s at start, and its launcher killed it).
  static constexpr std::int64_t kProbePeriodNs = 1'000'000'000;
  static constexpr std::int64_t kQuickPeriodNs = 250'000'000;
  static constexpr int kQuickProbes = 4;

  /// A disabled ClockSync (a service whose participant reads the clock topics raw: the recorder) measures nothing.
  static std::unique_ptr<ClockSync> disabled();
  /// warn_offset_ns: |offset| beyond it is reported loudly (log and status).
  ClockSync(dds::Participant& p, std::string service, std::shared_ptr<spdlog::logger> log, std::int64_t warn_offset_ns);
  ~ClockSync();
  ClockSync(const ClockSync&) = delete;
  ClockSync& operator=(const ClockSync&) = delete;

  /// The estimates that changed since the last call, stamped now_ns, published on pogo/clock/offset; warns (log and
  /// status) for each beyond the bound. Call from the service's own thread.
  std::vector<graph::ClockOffset> take(std::int64_t now_ns, StatusReporter& status);

 private:
  ClockSync() = default;
  struct Endpoints;
  void run();
  void report(const graph::ClockOffset& o, std::int64_t now_ns, StatusReporter& status);

  std::string service_;
  std::shared_ptr<spdlog::logger> log_;
  std::int64_t warn_offset_ns_ = 0;
  std::unique_ptr<Endpoints> endpoints_;
  std::mutex mutex_;
  ClockOffsets offsets_;
  std::set<std::string> changed_;
  std::map<std::string, RateLimiter> warned_;
  std::set<std::string> beyond_;
  std::int64_t reported_step_ns_ = 0;
  std::thread thread_;
};

}  // namespace pogo::service
