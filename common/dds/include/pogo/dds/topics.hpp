#pragma once
// Every topic of the graph in one table: name, IDL type, QoS profile. Naming rule: pogo/<area>/<what>,
// one topic per kind of sample for all vehicles, keyed by vehicle_id (status by service name).

#include <array>
#include <string_view>

namespace pogo::dds {

struct TopicInfo {
  std::string_view name;
  std::string_view type;     ///< fully scoped IDL type name
  std::string_view profile;  ///< data_writer / data_reader profile in deploy/dds/profiles.xml
};

inline constexpr TopicInfo kPoseTopic{"pogo/mocap/pose", "pogo::msg::MocapPose", "stream"};
inline constexpr TopicInfo kStateTopic{"pogo/state", "pogo::msg::VehicleState", "stream"};
inline constexpr TopicInfo kCommandTopic{"pogo/command", "pogo::msg::ControlCommand", "stream"};
/// The goal in force per vehicle, published by the controller (latched: outlives the tool that asked).
inline constexpr TopicInfo kGoalTopic{"pogo/goal", "pogo::msg::Goal", "latched"};
/// Goals asked for by the tools; each is answered on kReplyTopic.
inline constexpr TopicInfo kGoalRequestTopic{"pogo/goal/request", "pogo::msg::Goal", "event"};
inline constexpr TopicInfo kRadioStatusTopic{"pogo/radio/status", "pogo::msg::RadioLinkStatus", "event"};
inline constexpr TopicInfo kTruthTopic{"pogo/emulator/truth", "pogo::msg::EmulatorTruth", "stream"};
inline constexpr TopicInfo kEmulatorControlTopic{"pogo/emulator/control", "pogo::msg::EmulatorControl", "event"};
inline constexpr TopicInfo kStatusTopic{"pogo/status", "pogo::msg::ServiceStatus", "event"};
/// The acting service's answer to every goal request and emulator control.
inline constexpr TopicInfo kReplyTopic{"pogo/reply", "pogo::msg::CommandReply", "event"};

inline constexpr std::array kAllTopics{kPoseTopic,        kStateTopic, kCommandTopic,         kGoalTopic,   kGoalRequestTopic,
                                       kRadioStatusTopic, kTruthTopic, kEmulatorControlTopic, kStatusTopic, kReplyTopic};

}  // namespace pogo::dds
