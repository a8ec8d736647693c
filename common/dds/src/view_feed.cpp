#include "pogo/dds/view_feed.hpp"

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/msg/GoalPubSubTypes.h"
#include "pogo/msg/ServiceLogPubSubTypes.h"
#include "pogo/msg/VehicleStatePubSubTypes.h"
#include "pogo/msg/convert.hpp"

namespace pogo::dds {

bool ViewFeed::feeds(std::string_view topic) {
  return topic == kStateTopic.name || topic == kGoalTopic.name || topic == kLogTopic.name;
}

std::vector<view::ViewMessage> ViewFeed::on_sample(std::string_view topic, std::span<const std::uint8_t> cdr) {
  if (topic == kStateTopic.name) {
    const auto wire = decode_cdr<msg::VehicleStatePubSubType>(cdr);
    const auto state = wire ? msg::from_msg(*wire) : std::nullopt;
    if (!state) {
      ++rejected_;
      return {};
    }
    return builder_.on_state(*state);
  }
  if (topic == kLogTopic.name) {
    const auto wire = decode_cdr<msg::ServiceLogPubSubType>(cdr);
    const auto line = wire ? msg::from_msg(*wire) : std::nullopt;
    if (!line) {
      ++rejected_;
      return {};
    }
    return {view::log_line(*line)};
  }
  if (topic == kGoalTopic.name) {
    const auto wire = decode_cdr<msg::GoalPubSubType>(cdr);
    const auto goal = wire ? msg::from_msg(*wire) : std::nullopt;
    if (!goal) {
      ++rejected_;
      return {};
    }
    builder_.on_goal(*goal);
  }
  return {};
}

}  // namespace pogo::dds
