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
  const auto rejected = [&] {
    ++rejected_;
    return std::vector<view::ViewMessage>{};
  };
  if (topic == kStateTopic.name) {
    const auto state = decode_plain<msg::VehicleStatePubSubType>(cdr);
    return state ? builder_.on_state(*state) : rejected();
  }
  if (topic == kLogTopic.name) {
    const auto line = decode_plain<msg::ServiceLogPubSubType>(cdr);
    return line ? std::vector<view::ViewMessage>{view::log_line(*line)} : rejected();
  }
  if (topic == kGoalTopic.name) {
    const auto goal = decode_plain<msg::GoalPubSubType>(cdr);
    if (!goal) return rejected();
    builder_.on_goal(*goal);
  }
  return {};
}

}  // namespace pogo::dds
