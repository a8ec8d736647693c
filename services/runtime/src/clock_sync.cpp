#include "pogo/service/clock_sync.hpp"

#include <cmath>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <random>
#include <utility>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/leading_string_filter.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/msg/convert.hpp"
#include "pogo/service/service.hpp"

namespace pogo::service {
namespace {

constexpr std::int64_t kStepReportNs = 10'000'000;  // a host step smaller than this is left to the offsets' own noise
constexpr std::int64_t kWarnAgainNs = 10'000'000'000;
constexpr std::size_t kSentKept = 16;                // probes whose echoes are still taken (a peer slower than 16 s: none)

double ms(std::int64_t ns) { return static_cast<double>(ns) * 1e-6; }

/// This host: its kernel's boot id (every process on one kernel reads the same CLOCK_MONOTONIC), or $POGO_CLOCK_HOST,
/// which a test that plays several hosts with network namespaces of one kernel sets per namespace, so that the
/// exchange itself is measured there.
std::string host_identity() {
  if (const char* env = std::getenv("POGO_CLOCK_HOST"); env != nullptr && *env != '\0') return std::string(env).substr(0, 64);
  std::ifstream f("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(f, id);
  return id.substr(0, 64);
}

}  // namespace

struct ClockSync::Endpoints {
  Endpoints(dds::Participant& p, const std::string& service)
      : probes_out(p, dds::kClockProbeTopic),
        probes_in(p, dds::kClockProbeTopic),
        echoes_out(p, dds::kClockEchoTopic),
        // Only the echoes of this service's probes, filtered by the writers: with every service echoing every probe,
        // unfiltered each echo would go to every service (6 services: 6 times the packets).
        echoes_in(p, dds::kClockEchoTopic, dds::ContentFilter{"pogo/clock/echo to " + service, dds::kLeadingStringFilter, "requester", {service}}),
        offsets(p, dds::kClockOffsetTopic) {}
  dds::Writer<msg::ClockProbePubSubType> probes_out;
  dds::Reader<msg::ClockProbePubSubType> probes_in;
  dds::Writer<msg::ClockProbePubSubType> echoes_out;
  dds::Reader<msg::ClockProbePubSubType> echoes_in;
  dds::Writer<msg::ClockOffsetPubSubType> offsets;
  eprosima::fastdds::dds::GuardCondition stop;
  dds::Trigger trigger;  // last: destroyed first, while the conditions it waits on still exist
};

std::unique_ptr<ClockSync> ClockSync::disabled() { return std::unique_ptr<ClockSync>(new ClockSync()); }

ClockSync::ClockSync(dds::Participant& p, std::string service, std::shared_ptr<spdlog::logger> log, std::int64_t warn_offset_ns)
    : service_(std::move(service)), log_(std::move(log)), warn_offset_ns_(warn_offset_ns), endpoints_(std::make_unique<Endpoints>(p, service_)) {
  endpoints_->trigger.attach(endpoints_->probes_in.data_condition());
  endpoints_->trigger.attach(endpoints_->echoes_in.data_condition());
  endpoints_->trigger.attach(endpoints_->stop);
  thread_ = std::thread([this] { run(); });
}

ClockSync::~ClockSync() {
  if (!endpoints_) return;
  endpoints_->stop.set_trigger_value(true);
  if (thread_.joinable()) thread_.join();
}

void ClockSync::run() {
  Endpoints& e = *endpoints_;
  std::uint64_t sequence = 0;
  std::deque<std::pair<std::uint64_t, std::int64_t>> sent;  // sequence, t0: an echo must name a probe we sent
  std::int64_t next_probe_ns = dds::graph_now_ns();
  const std::string host = host_identity();
  const std::int64_t anchor = dds::graph_clock_anchor_ns();
  const std::uint64_t instance = (static_cast<std::uint64_t>(std::random_device{}()) << 32) ^ std::random_device{}();
  while (!e.stop.get_trigger_value()) {
    const std::int64_t wait_ns = std::max<std::int64_t>(0, next_probe_ns - dds::graph_now_ns());
    if (e.trigger.wait(static_cast<double>(wait_ns) * 1e-9) == dds::Trigger::Wake::kShutdown) break;
    for (auto& probe : e.probes_in.take_all()) {
      const std::int64_t t1 = dds::graph_now_ns();
      if (probe.requester() == service_ || probe.responder().size() != 0) continue;
      probe.responder(service_);
      probe.responder_host(host);
      probe.responder_anchor_ns(anchor);
      probe.responder_instance(instance);
      probe.responder_received_ns(t1);
      const std::int64_t t2 = dds::graph_now_ns();
      probe.responder_sent_ns(t2);
      probe.stamp_ns(t2);
      e.echoes_out.write(probe);
    }
    for (const auto& echo : e.echoes_in.take_all()) {
      const std::int64_t t3 = dds::graph_now_ns();
      if (echo.requester() != service_) continue;
      bool ours = false;
      for (const auto& [seq, t0] : sent) ours = ours || (seq == echo.probe_number() && t0 == echo.requester_sent_ns());
      if (!ours) continue;
      ClockExchange x{echo.requester_sent_ns(), echo.responder_received_ns(), echo.responder_sent_ns(), t3, std::nullopt,
                      echo.responder_instance()};
      if (!host.empty() && echo.responder_host().to_string() == host) x.same_host_offset_ns = echo.responder_anchor_ns() - anchor;
      const std::lock_guard<std::mutex> lock(mutex_);
      const std::string responder = echo.responder().to_string();
      if (offsets_.add(responder, x)) changed_.insert(responder);
    }
    const std::int64_t now = dds::graph_now_ns();
    if (now >= next_probe_ns) {
      msg::ClockProbe probe;
      probe.requester(service_);
      probe.requester_host(host);
      probe.requester_anchor_ns(anchor);
      probe.probe_number(++sequence);
      probe.requester_sent_ns(dds::graph_now_ns());
      probe.stamp_ns(probe.requester_sent_ns());
      sent.emplace_back(sequence, probe.requester_sent_ns());
      while (sent.size() > kSentKept) sent.pop_front();
      e.probes_out.write(probe);
      next_probe_ns = now + (sequence < static_cast<std::uint64_t>(kQuickProbes) ? kQuickPeriodNs : kProbePeriodNs);
    }
  }
}

std::vector<graph::ClockOffset> ClockSync::take(std::int64_t now_ns, StatusReporter& status) {
  std::vector<graph::ClockOffset> out;
  if (!endpoints_) return out;
  {
    // Most wakes (the emulator's 1 kHz loop) have nothing new: they pay for one lock, not the host-step check.
    const std::lock_guard<std::mutex> lock(mutex_);
    if (changed_.empty()) return out;
  }
  const std::int64_t step = dds::host_step_ns();
  if (std::llabs(step - reported_step_ns_) > kStepReportNs) {
    log_->warn("the host's clock stepped by {:+.3f} s (now {:+.3f} s from this process's clock, which does not step: stamps of "
               "processes started after the step differ from this one's by that much; pogo/clock/offset shows it)",
               ms(step - reported_step_ns_) * 1e-3, ms(step) * 1e-3);
    reported_step_ns_ = step;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& peer : changed_) {
      const auto est = offsets_.estimate(peer, now_ns);
      if (!est) continue;
      graph::ClockOffset o;
      o.service = service_;
      o.peer = peer;
      o.stamp_ns = now_ns;
      o.offset_ns = est->offset_ns;
      o.round_trip_ns = est->round_trip_ns;
      o.exchanges = est->exchanges;
      o.same_host = est->same_host;
      o.host_step_ns = step;
      out.push_back(std::move(o));
    }
    changed_.clear();
  }
  for (const auto& o : out) {
    if (!endpoints_->offsets.write(msg::to_msg(o))) ++status.write_failures;
    report(o, now_ns, status);
  }
  return out;
}

void ClockSync::report(const graph::ClockOffset& o, std::int64_t now_ns, StatusReporter& status) {
  if (std::llabs(o.offset_ns) <= warn_offset_ns_) {
    if (beyond_.erase(o.peer) != 0) {
      log_->info("clock of {}: {:+.3f} ms from this one, back within {:.3f} ms", o.peer, ms(o.offset_ns), ms(warn_offset_ns_));
    }
    return;
  }
  auto [it, first] = warned_.try_emplace(o.peer, RateLimiter(kWarnAgainNs));
  const bool newly = beyond_.insert(o.peer).second;
  if (!newly && !it->second.allow(now_ns)) return;
  if (newly) it->second.allow(now_ns);
  char what[240];
  if (o.same_host) {
    // Exact, and compensated wherever stamps are compared: the host's clock stepped between the two processes' starts.
    std::snprintf(what, sizeof(what), "clock of %s is %+.1f ms from this one on this host (its clock stepped between their starts; "
                  "compared through the offset exactly)", o.peer.c_str(), ms(o.offset_ns));
    log_->info("{}", what);
    return;
  }
  std::snprintf(what, sizeof(what), "clock of %s is %+.1f ms from this one (bound %.1f ms, round trip %.3f ms): synchronise the hosts",
                o.peer.c_str(), ms(o.offset_ns), ms(warn_offset_ns_), ms(o.round_trip_ns));
  log_->warn("{}", what);
  status.error(what);
}

}  // namespace pogo::service
