#include "raw_taps.hpp"

#include <algorithm>

#include "pogo/dds/topics.hpp"
#include "pogo/schemas/schemas.hpp"

namespace pogo::recorder {

RawTaps::RawTaps(dds::Participant& participant, const Recording& recording, dds::Trigger& trigger, view::ViewParams view)
    : view_(std::move(view)) {
  for (const auto& t : dds::kAllTopics) {
    if (!recording.wants(t.name)) continue;
    const auto* schema = pogo::schemas::find(t.type);
    // The record_* profiles keep a deep history: a burst between two wakes must not overwrite samples.
    auto reader = std::make_unique<dds::RawReader>(participant, std::string(t.name), std::string(t.type),
                                                   schema != nullptr && schema->keyed, pogo::dds::deep_history_profile(t.profile));
    trigger.attach(reader->data_condition());
    subs_.push_back({std::string(t.name), std::string(t.type), std::move(reader)});
  }
}

bool RawTaps::drain(Recording& recording, service::ServiceContext& ctx) {
  batch_.clear();
  for (auto& s : subs_) {
    for (auto& sample : s.reader->take_all()) batch_.push_back({&s, std::move(sample)});
  }
  // One wake can hold samples of several topics: in the file they go in the order they arrived.
  std::stable_sort(batch_.begin(), batch_.end(), [](const Pending& a, const Pending& b) {
    return a.sample.reception_stamp_ns < b.sample.reception_stamp_ns;
  });
  for (const auto& p : batch_) {
    ++ctx.status.samples_in;
    const auto s = recording.record(p.from->topic, p.from->type, p.sample.cdr, p.sample.source_stamp_ns,
                                    p.sample.reception_stamp_ns);
    if (!s) {
      ctx.log->error("{}", s.error().message);
      ctx.status.error(s.error().message);
      return false;
    }
    ++ctx.status.samples_out;
    if (!record_views(recording, p, ctx)) return false;
  }
  return true;
}

bool RawTaps::record_views(Recording& recording, const Pending& p, service::ServiceContext& ctx) {
  if (!dds::ViewFeed::feeds(p.from->topic)) return true;
  const auto rejected_before = view_.rejected();
  const auto messages = view_.on_sample(p.from->topic, p.sample.cdr);
  ctx.status.rejected += view_.rejected() - rejected_before;  // recorded as it came, but not drawn
  for (const auto& m : messages) {
    if (!recording.wants(m.topic)) continue;
    const auto channel = std::find_if(view::view_channels().begin(), view::view_channels().end(),
                                      [&](const view::ViewChannelSource& c) { return c.channel.topic == m.topic; });
    const auto s = recording.record(m.topic, channel->channel.schema->name, m.cdr, m.stamp_ns, p.sample.reception_stamp_ns);
    if (!s) {
      ctx.log->error("{}", s.error().message);
      ctx.status.error(s.error().message);
      return false;
    }
  }
  return true;
}

}  // namespace pogo::recorder
