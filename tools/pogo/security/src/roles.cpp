#include "pogo/security/roles.hpp"

#include <initializer_list>

#include "pogo/dds/topics.hpp"
#include "pogo/graph/service_names.hpp"

namespace pogo::security {

namespace {

using pogo::dds::TopicInfo;

std::string name(const TopicInfo& t) { return std::string(t.name); }

/// What every service does besides its own work: its heartbeat, the clock exchange and its measures.
Role service(std::string_view identity, std::string what, std::vector<std::string> publish, std::vector<std::string> subscribe) {
  for (const TopicInfo& t : std::initializer_list<TopicInfo>{dds::kStatusTopic, dds::kClockProbeTopic, dds::kClockEchoTopic,
                                                              dds::kClockOffsetTopic}) {
    publish.push_back(name(t));
  }
  subscribe.push_back(name(dds::kClockProbeTopic));
  subscribe.push_back(name(dds::kClockEchoTopic));
  return {std::string(identity), std::move(what), std::move(publish), std::move(subscribe), {}};
}

/// A tool reads the whole graph (an operator sees everything) and writes only the requests of its verb.
Role tool(std::string identity, std::string what, std::vector<std::string> publish) {
  return {std::move(identity), std::move(what), std::move(publish), {"pogo/*"}, {}};
}

std::vector<Role> make_roles() {
  namespace g = pogo::graph;
  const std::string reply = name(dds::kReplyTopic);
  std::vector<Role> roles{
      service(g::kMocapBridgeService, "the mocap bridge: the only writer of poses", {name(dds::kPoseTopic), name(dds::kPoseFrameTopic)}, {}),
      service(g::kEstimatorService, "the estimator: poses in, states out", {name(dds::kStateTopic), name(dds::kStateFrameTopic)},
              {name(dds::kPoseFrameTopic)}),
      service(g::kControllerService, "the controller: the only writer of commands and of the goals in force",
              {name(dds::kCommandTopic), name(dds::kCommandFrameTopic), name(dds::kGoalTopic), reply},
              {name(dds::kStateFrameTopic), name(dds::kGoalRequestTopic), name(dds::kTelemetryFrameTopic)}),
      service(g::kRadioBridgeService, "the radio bridge: commands and poses to the vehicles, their telemetry and params back",
              {name(dds::kRadioStatusTopic), name(dds::kRadioTelemetryTopic), name(dds::kTelemetryFrameTopic), name(dds::kParamsTopic), reply},
              {name(dds::kCommandFrameTopic), name(dds::kPoseFrameTopic), name(dds::kParamRequestTopic)}),
      service(g::kEmulatorService, "the plant emulator: its truth, and its controls (reset, push, faults)",
              {name(dds::kTruthTopic), name(dds::kTruthFrameTopic), reply}, {name(dds::kEmulatorControlTopic)}),
      // Reads everything (its participant reads every topic, not only pogo/*); runs no clock exchange.
      {std::string(g::kRecorderService), "the recorder: reads every topic", {name(dds::kStatusTopic)}, {"*"}, {}},
      tool("tool-goal", "pogo goal: asks the controller for a goal", {name(dds::kGoalRequestTopic)}),
      tool("tool-mission", "pogo mission: goals, and the emulator's reset",
           {name(dds::kGoalRequestTopic), name(dds::kEmulatorControlTopic)}),
      tool("tool-experiment", "pogo experiment: goals, and the emulator's reset and pushes",
           {name(dds::kGoalRequestTopic), name(dds::kEmulatorControlTopic)}),
      tool("tool-param", "pogo param and pogo log: param reads and writes through the radio bridge", {name(dds::kParamRequestTopic)}),
      tool("tool-emulator", "pogo emulator: the emulator's controls", {name(dds::kEmulatorControlTopic)}),
      tool("tool-topic", "pogo topic: reads only", {}),
      tool("tool-clock", "pogo clock: reads only", {}),
      tool("tool-bench", "the latency benchmark: its own pair's topic and hover goals",
           {"pogo/bench/*", name(dds::kGoalRequestTopic)}),
  };
  // Republishes a recording for viewers under other names (--remap pogo/state=replay/state): a played sample can never
  // be taken for the live graph's (a state, a telemetry reading, a clock echo or a reply each steer a service).
  Role play = tool("tool-play", "pogo play: republishes recordings, under names outside pogo/* only", {"*"});
  play.deny_publish = {"pogo/*"};
  roles.push_back(std::move(play));
  return roles;
}

}  // namespace

const std::vector<Role>& graph_roles() {
  static const std::vector<Role> roles = make_roles();
  return roles;
}

const Role* find_role(const std::string& identity) {
  for (const Role& r : graph_roles()) {
    if (r.identity == identity) return &r;
  }
  return nullptr;
}

}  // namespace pogo::security
