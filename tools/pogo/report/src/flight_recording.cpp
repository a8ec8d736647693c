#include "pogo/report/flight_recording.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/mcap/reader.hpp"
#include "pogo/msg/convert.hpp"

namespace pogo::cli {
namespace {

/// Decodes one message of a graph type; false when it is not valid CDR of the type or is refused.
template <class PubSubType, class Sample, class Convert>
bool take(const mcap::Message& m, std::vector<Sample>& out, Convert convert) {
  const auto msg = pogo::dds::decode_cdr<PubSubType>(m.data);
  if (!msg) return false;
  const auto sample = convert(*msg);
  if (!sample) return false;
  out.push_back(*sample);
  return true;
}

template <class PubSubType>
bool decodes(const mcap::Message& m) {
  return pogo::dds::decode_cdr<PubSubType>(m.data).has_value();
}

bool take_status(const mcap::Message& m, report::Recording& rec) {
  const auto status = pogo::dds::decode_cdr<msg::ServiceStatusPubSubType>(m.data);
  if (!status) return false;
  auto& runs = rec.service_runs[status->service().to_string()];
  const auto at = std::lower_bound(runs.begin(), runs.end(), status->started_ns());
  if (at == runs.end() || *at != status->started_ns()) runs.insert(at, status->started_ns());
  return true;
}

const auto kFromMsg = [](const auto& m) { return msg::from_msg(m); };

bool take_message(const std::string& topic, const mcap::Message& m, report::Recording& rec) {
  namespace d = pogo::dds;
  if (topic == d::kPoseTopic.name) return take<msg::MocapPosePubSubType>(m, rec.poses, kFromMsg);
  if (topic == d::kStateTopic.name) return take<msg::VehicleStatePubSubType>(m, rec.states, kFromMsg);
  if (topic == d::kCommandTopic.name) return take<msg::ControlCommandPubSubType>(m, rec.commands, kFromMsg);
  if (topic == d::kGoalTopic.name) return take<msg::GoalPubSubType>(m, rec.goals, kFromMsg);
  if (topic == d::kTruthTopic.name) return take<msg::EmulatorTruthPubSubType>(m, rec.truth, kFromMsg);
  if (topic == d::kRadioStatusTopic.name) return take<msg::RadioLinkStatusPubSubType>(m, rec.radio, kFromMsg);
  if (topic == d::kRadioTelemetryTopic.name) return take<msg::RadioTelemetryPubSubType>(m, rec.telemetry, kFromMsg);
  if (topic == d::kClockOffsetTopic.name) return take<msg::ClockOffsetPubSubType>(m, rec.clock, kFromMsg);
  if (topic == d::kStatusTopic.name) return take_status(m, rec);
  if (topic == d::kEmulatorControlTopic.name) return decodes<msg::EmulatorControlPubSubType>(m);
  return true;  // not a graph topic: counted, not decoded
}

}  // namespace

report::Recording read_flight_recording(const std::string& path) {
  auto reader = mcap::Reader::open(path);
  if (!reader) throw std::runtime_error(path + ": " + reader.error().message);
  const mcap::FileInfo& info = reader->info();
  report::Recording rec;
  // Channels of one topic (a recording split or resumed) share a tally.
  std::map<std::uint16_t, std::size_t> tally_of_channel;
  std::map<std::string, std::size_t> tally_of_topic;
  const auto tally = [&](const mcap::Channel& ch) -> report::TopicTally& {
    const auto known = tally_of_channel.find(ch.id);
    if (known != tally_of_channel.end()) return rec.topics[known->second];
    auto [it, fresh] = tally_of_topic.emplace(ch.topic, rec.topics.size());
    if (fresh) {
      const auto schema = info.schemas.find(ch.schema_id);
      rec.topics.push_back({ch.topic, schema == info.schemas.end() ? std::string("(no schema)") : schema->second.name});
    }
    tally_of_channel[ch.id] = it->second;
    return rec.topics[it->second];
  };
  for (const auto& entry : info.channels) tally(entry.second);  // channels without messages are listed too
  bool first = true;
  const auto status = reader->for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
    const auto log_ns = static_cast<report::StampNs>(m.log_time_ns);
    if (first || log_ns < rec.start_ns) rec.start_ns = log_ns;
    if (first || log_ns > rec.end_ns) rec.end_ns = log_ns;
    first = false;
    report::TopicTally& t = tally(c);
    t.add(log_ns);
    if (!take_message(c.topic, m, rec)) ++t.rejected;
    return true;
  });
  if (info.damage) {
    rec.damaged = true;
    rec.damage = info.damage->message;
  } else if (!status) {
    rec.damaged = true;
    rec.damage = status.error().message;
  }
  return rec;
}

}  // namespace pogo::cli
