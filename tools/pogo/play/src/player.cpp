#include "pogo/play/player.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "pogo/dds/raw_key.hpp"
#include "pogo/dds/raw_writer.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/mcap/reader.hpp"
#include "pogo/play/topic_selection.hpp"

namespace pogo::play {
namespace {

std::int64_t monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// The last stretch before a message is due is spun on the clock (a vDSO read, no system call) rather
/// than slept, which hides the sleep's wake-up latency; it costs at most this much CPU per message.

/// Sleeps until `due_ns` (CLOCK_MONOTONIC) with absolute sleeps of at most 100 ms, so a long gap in the
/// recording still notices a shutdown, spinning the last `spin_ns`. False when shutdown was requested.
bool sleep_until(std::int64_t due_ns, std::int64_t spin_ns = 0) {
  constexpr std::int64_t kSliceNs = 100'000'000;
  for (;;) {
    if (pogo::dds::Shutdown::requested()) return false;
    const std::int64_t now = monotonic_now_ns();
    if (now >= due_ns - spin_ns) break;
    const std::int64_t until = std::min(due_ns - spin_ns, now + kSliceNs);
    const timespec ts{static_cast<time_t>(until / 1'000'000'000), static_cast<long>(until % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);  // EINTR or a slice: look again
  }
  while (monotonic_now_ns() < due_ns) {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  return true;
}

void use_realtime_scheduling(int priority) {
  if (priority == 0) return;
  sched_param param{};
  param.sched_priority = priority;
  if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); rc != 0) {
    throw std::runtime_error(std::string("--realtime: SCHED_FIFO refused (needs CAP_SYS_NICE or an rtprio limit): ") +
                             std::strerror(rc));
  }
}

/// The QoS profile of a topic: the topic table's entry for the recorded name, else for the name it plays
/// under, else "event" (reliable) for topics the table does not know.
std::string profile_of(const std::string& recorded, const std::string& played) {
  for (const std::string* name : {&recorded, &played}) {
    for (const auto& t : pogo::dds::kAllTopics) {
      if (t.name == *name) return std::string(t.profile);
    }
  }
  return "event";
}

struct ChannelPlan {
  std::string recorded_topic;
  std::string played_topic;
  std::string type_name;
  pogo::dds::KeyLayout key;
  std::string profile;
};

ChannelPlan plan_channel(const mcap::FileInfo& info, const mcap::Channel& c, const TopicRemap& remap) {
  const std::string what = "channel '" + c.topic + "'";
  if (c.message_encoding != "cdr") {
    throw std::invalid_argument(what + ": message encoding '" + c.message_encoding + "' is not cdr (not DDS data)");
  }
  const auto schema = info.schemas.find(c.schema_id);
  if (c.schema_id == 0 || schema == info.schemas.end()) throw std::invalid_argument(what + ": has no schema");
  if (schema->second.encoding != "omgidl") {
    throw std::invalid_argument(what + ": schema encoding '" + schema->second.encoding + "' is not omgidl");
  }
  const auto key = pogo::dds::key_layout_from_idl(schema->second.data_text(), schema->second.name);
  if (!key) throw std::invalid_argument(what + ": schema '" + schema->second.name + "': " + key.error().message);
  ChannelPlan p{c.topic, remap.apply(c.topic), schema->second.name, *key, ""};
  p.profile = profile_of(p.recorded_topic, p.played_topic);
  return p;
}

/// A channel in one of Foxglove's own schemas: a view the recorder derived from the graph's samples (pogo/view/*), not
/// the graph's data. A live view draws it again from the played states, so it is not played.
bool derived_view(const mcap::FileInfo& info, const mcap::Channel& c) {
  const auto schema = info.schemas.find(c.schema_id);
  return schema != info.schemas.end() && schema->second.name.starts_with("foxglove::");
}

struct Publication {
  ChannelPlan plan;
  std::unique_ptr<pogo::dds::RawWriter> writer;
};

}  // namespace

PlayReport play(const PlayerConfig& config, std::ostream& log) {
  config.playback.validate();
  if (!(config.wait_s >= 0.0) || !std::isfinite(config.wait_s)) {
    throw std::invalid_argument("--wait: must be a non-negative number of seconds, got " + std::to_string(config.wait_s));
  }
  if (config.realtime_priority < 0 || config.realtime_priority > 99) {  // 0: not asked for
    throw std::invalid_argument("--realtime: priority must be 1 to 99, got " + std::to_string(config.realtime_priority));
  }
  if (config.spin_ns < 0 || config.spin_ns > 50'000'000) {
    throw std::invalid_argument("--spin-us: must be 0 to 50000 us, got " + std::to_string(config.spin_ns / 1000));
  }
  const TopicSelection selection(config.topics);
  const TopicRemap remap(config.remaps);

  auto opened = mcap::Reader::open(config.file);
  if (!opened) throw std::runtime_error(config.file + ": " + opened.error().message);
  const mcap::Reader reader = std::move(opened).value();
  const mcap::FileInfo& info = reader.info();
  if (info.damage) {
    log << "pogo play: warning: " << config.file << ": " << info.damage->message << "; playing the "
        << info.statistics.message_count << " readable messages";
    if (!info.skipped_chunks.empty()) log << " (" << info.skipped_chunks.size() << " damaged chunks left out)";
    log << "\n";
  }

  std::vector<std::string> recorded_topics;
  for (const auto& [id, c] : info.channels) recorded_topics.push_back(c.topic);
  for (const auto& p : selection.unmatched(recorded_topics)) log << "pogo play: warning: --topics '" << p << "' matches no topic\n";
  for (const auto& t : remap.unmatched(recorded_topics)) log << "pogo play: warning: --remap: no topic '" << t << "' recorded\n";

  // One writer per topic played (channels remapped onto one topic share it, if their types agree).
  std::map<std::uint16_t, ChannelPlan> plans;
  std::map<std::string, const ChannelPlan*> by_played_topic;
  for (const auto& [id, c] : info.channels) {
    if (!selection.selects(c.topic)) continue;
    if (derived_view(info, c)) {
      log << "pogo play: " << c.topic << ": a view the recorder drew (" << info.schemas.at(c.schema_id).name
          << "), not played: a live view draws it from the played states\n";
      continue;
    }
    const ChannelPlan& plan = plans.emplace(id, plan_channel(info, c, remap)).first->second;
    const auto [other, fresh] = by_played_topic.emplace(plan.played_topic, &plan);
    if (!fresh && other->second->type_name != plan.type_name) {
      throw std::invalid_argument("--remap: '" + other->second->recorded_topic + "' (" + other->second->type_name +
                                  ") and '" + plan.recorded_topic + "' (" + plan.type_name + ") both play on '" +
                                  plan.played_topic + "'");
    }
  }
  PlayReport report;
  if (plans.empty() || info.statistics.message_count == 0) {
    log << "pogo play: nothing to play in " << config.file << "\n";
    return report;
  }
  const PlayWindow window =
      play_window(info.statistics.message_start_time, info.statistics.message_end_time, config.playback);

  pogo::dds::Participant participant(config.dds);
  std::map<std::string, Publication> publications;
  std::map<std::uint16_t, Publication*> by_channel;
  for (const auto& [id, plan] : plans) {
    auto [it, fresh] = publications.try_emplace(plan.played_topic);
    if (fresh) {
      it->second.plan = plan;
      it->second.writer = std::make_unique<pogo::dds::RawWriter>(participant, plan.played_topic, plan.type_name,
                                                                 plan.key, plan.profile);
    }
    by_channel[id] = &it->second;
  }

  if (config.wait_s > 0.0 && !sleep_until(monotonic_now_ns() + static_cast<std::int64_t>(config.wait_s * 1e9))) {
    report.interrupted = true;
    return report;
  }
  for (const auto& [topic, pub] : publications) {
    log << "pogo play: " << topic << " (" << pub.plan.type_name << ", " << pub.plan.profile << "): "
        << pub.writer->matched() << " subscriber(s)\n";
  }

  // Absolute sleeps want no timer slack (50 us by default), or every message is that much late. Only
  // this thread is made real-time: the middleware's threads were started with the normal policy.
  ::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  use_realtime_scheduling(config.realtime_priority);
  // The playback clock starts once the first message is in hand: reading its chunk (decompressing,
  // checking the CRC) takes a while, which would otherwise make the first message late.
  std::optional<Schedule> schedule;
  std::vector<std::int64_t> errors_ns;
  std::int64_t last_write_ns = 0;
  for (std::uint64_t pass = 0; pass == 0 || config.playback.loop; ++pass) {
    ++report.passes;
    const auto status = reader.for_each_message(
        [&](const mcap::Channel& c, const mcap::Message& m) {
          const auto it = by_channel.find(c.id);
          if (it == by_channel.end()) return true;
          if (!schedule) {
            schedule.emplace(window, config.playback.rate, monotonic_now_ns());
            last_write_ns = schedule->pass_start_ns(0);
          }
          const std::int64_t due = schedule->due_ns(m.log_time_ns, pass);
          if (!sleep_until(due, config.spin_ns)) return false;
          const std::int64_t now = monotonic_now_ns();
          pogo::dds::RawWriter& w = *it->second->writer;
          const bool ok = config.recorded_stamps ? w.write(m.data, static_cast<std::int64_t>(m.publish_time_ns))
                                                 : w.write(m.data);
          last_write_ns = now;
          if (!ok) {
            ++report.failures;
            return true;
          }
          errors_ns.push_back(now - due);
          ++report.played;
          ++report.per_topic[it->second->plan.played_topic];
          return true;
        },
        window.start_ns, window.end_ns);
    if (pogo::dds::Shutdown::requested()) {
      report.interrupted = true;
      break;
    }
    if (!status.ok() && (!info.damage || status.error().message != info.damage->message) && !report.read_error) {
      report.read_error = status.error().message;  // that chunk was left out; the rest was played
    }
    if (!schedule) {  // the selected topics have no message in the window
      log << "pogo play: no message of the selected topics in the window\n";
      break;
    }
    // A pass ends when its window does, even if its last message came earlier.
    if (config.playback.loop && !sleep_until(schedule->pass_start_ns(pass + 1))) {
      report.interrupted = true;
      break;
    }
  }
  if (schedule) report.duration_s = static_cast<double>(last_write_ns - schedule->pass_start_ns(0)) * 1e-9;
  report.timing = summarize_timing(std::move(errors_ns));
  return report;
}

std::string summary_line(const PlayReport& r) {
  std::ostringstream o;
  o << "pogo play: " << r.played << " messages";
  if (r.passes > 1) o << " in " << r.passes << " passes";
  char buf[64];
  std::snprintf(buf, sizeof buf, " over %.3f s", r.duration_s);
  o << buf << " (";
  bool first = true;
  for (const auto& [topic, n] : r.per_topic) {
    o << (first ? "" : ", ") << topic << " " << n;
    first = false;
  }
  std::snprintf(buf, sizeof buf, "); timing error p50 %.0f us, p99 %.0f us, max %.0f us", r.timing.p50_us,
                r.timing.p99_us, r.timing.max_us);
  o << buf;
  if (r.failures > 0) o << "; " << r.failures << " refused by the writer";
  if (r.interrupted) o << "; interrupted";
  if (r.read_error) o << "; left out a damaged chunk: " << *r.read_error;
  return o.str();
}

}  // namespace pogo::play
