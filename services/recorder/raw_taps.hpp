#pragma once
// The recorder's subscriptions: one raw reader per recorded topic (no code per type: the types are known only by
// their embedded IDL schemas), all attached to the recorder's one trigger, drained into the recording in the order the
// samples arrived. The 3-D panel's views (pogo/view/*, Foxglove's schemas) are drawn from the recorded states and goals
// as the live view draws them, and recorded beside them: a recording opens in Foxglove's 3-D panel.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pogo/dds/participant.hpp"
#include "pogo/dds/raw_reader.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/dds/view_feed.hpp"
#include "pogo/recorder/recording.hpp"
#include "pogo/service/service.hpp"

namespace pogo::recorder {

class RawTaps {
 public:
  /// A reader for each topic of the graph the recording wants, attached to trigger; the views drawn with `view`.
  RawTaps(dds::Participant& participant, const Recording& recording, dds::Trigger& trigger, view::ViewParams view);

  std::size_t size() const { return subs_.size(); }
  /// Every sample taken since the last call into the recording; false (logged, in the status) when a write failed.
  bool drain(Recording& recording, service::ServiceContext& ctx);

 private:
  struct Subscription {
    std::string topic;
    std::string type;  ///< the IDL type, for the channel
    std::unique_ptr<dds::RawReader> reader;
  };
  struct Pending {
    const Subscription* from;
    dds::RawSample sample;
  };
  bool record_views(Recording& recording, const Pending& p, service::ServiceContext& ctx);

  std::vector<Subscription> subs_;
  dds::ViewFeed view_;
  std::vector<Pending> batch_;
};

}  // namespace pogo::recorder
