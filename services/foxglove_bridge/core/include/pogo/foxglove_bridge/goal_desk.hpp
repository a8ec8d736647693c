#pragma once
// Goals and emergency stops from the live view (control.enabled): what a browser publishes on its pogo/goal/request
// channel (Foxglove's Publish panel, JSON), turned into the same request `pogo goal` makes, repeated until the
// controller answers, and the answer said to that client. Pure: no DDS, no clock (time and request ids come in).
//
// Contract:
// 1. A message is a goal only if it is one: a JSON object with vehicle_id (one the desk may command), mode (GOAL_HOVER,
//    GOAL_BOUNCE, GOAL_LAND, GOAL_EMERGENCY_STOP, or hover, bounce, land, estop), position_m ({x, y, z} or [x, y, z],
//    finite; required to hover or bounce, (0, 0, 0) otherwise) and yaw_rad (finite, 0 when absent), and nothing else.
//    Anything else is refused with the reason, to that client, and never sent.
// 2. A goal is written at once and again every repeat_s until its reply comes or answer_timeout_s passed; the
//    outcome (accepted with the controller's words, refused or not yet with its reason, or no answer) goes to the client
//    that asked, once. A goal outlives the client that asked (an e-stop from a page closed at once still goes out).
// 3. A client may have at most kMaxPending goals unanswered: more are refused (a page cannot flood the controller).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "pogo/graph/samples.hpp"

namespace pogo::foxglove_bridge {

struct ControlParams {
  bool enabled = false;                ///< off: the server offers no clientPublish; goals from the view are refused
  std::vector<std::uint16_t> vehicles; ///< the vehicles the view may command; empty: any the controller flies
  double repeat_s = 0.5;               ///< a goal is written again this often until answered (pogo goal's cadence)
  double answer_timeout_s = 3.0;       ///< no reply by then: "no controller answered"
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// What the client is told of its goal: a status level and the words.
struct GoalOutcome {
  std::uint64_t client = 0;
  bool accepted = false;
  std::string message;
};

class GoalDesk {
 public:
  static constexpr std::size_t kMaxPending = 4;

  /// Throws std::invalid_argument for bad params (ControlParams::validate).
  explicit GoalDesk(ControlParams params);

  /// A message a client published on its goal channel. The goal to write now (stamped now_ns, numbered request_id, its
  /// requester naming the client and `via`), or the refusal to say to the client.
  std::variant<graph::Goal, std::string> take(std::uint64_t client, std::string_view json, std::int64_t now_ns,
                                              std::uint64_t request_id, const std::string& via);
  /// The goals to write again now (unanswered, repeat_s since their last write).
  std::vector<graph::Goal> due(std::int64_t now_ns);
  /// The reply to one of the desk's goals: its outcome for its client; nullopt for another requester's reply.
  std::optional<GoalOutcome> on_reply(const graph::CommandReply& reply);
  /// The goals answer_timeout_s old without a reply: "no controller answered" for their clients. They are forgotten.
  std::vector<GoalOutcome> expired(std::int64_t now_ns);
  std::size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    std::uint64_t client;
    graph::Goal goal;
    std::int64_t first_ns;
    std::int64_t last_ns;
  };
  ControlParams p_;
  std::map<std::uint64_t, Pending> pending_;  ///< by request id
};

}  // namespace pogo::foxglove_bridge
