#include "pogo/foxglove_bridge/goal_desk.hpp"

#include <gtest/gtest.h>

namespace pogo::foxglove_bridge {
namespace {

ControlParams on() {
  ControlParams p;
  p.enabled = true;
  p.vehicles = {1, 2};
  p.repeat_s = 0.5;
  p.answer_timeout_s = 3.0;
  return p;
}

constexpr std::int64_t kS = 1'000'000'000;

std::string refusal(GoalDesk& d, const std::string& json) {
  const auto r = d.take(7, json, 0, 1, "pogo-foxglove-bridge");
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : std::string("ACCEPTED");
}

TEST(GoalDesk, AGoalFromTheViewIsTheRequestPogoGoalMakes) {
  GoalDesk d(on());
  const auto r = d.take(7, R"({"vehicle_id": 1, "mode": "GOAL_BOUNCE", "position_m": {"x": 0.1, "y": -0.2, "z": 0.4}, "yaw_rad": 0.5})",
                        5 * kS, 0xabc, "pogo-foxglove-bridge (pid 1 on vm)");
  ASSERT_TRUE(std::holds_alternative<graph::Goal>(r)) << std::get<std::string>(r);
  const auto& g = std::get<graph::Goal>(r);
  EXPECT_EQ(g.vehicle_id, 1);
  EXPECT_EQ(g.mode, graph::GoalMode::kBounce);
  EXPECT_EQ(g.position_m, Eigen::Vector3d(0.1, -0.2, 0.4));
  EXPECT_EQ(g.yaw_rad, 0.5);
  EXPECT_EQ(g.stamp_ns, 5 * kS);
  EXPECT_EQ(g.request_id, 0xabcu);
  EXPECT_EQ(g.origin, graph::GoalOrigin::kRequested);
  EXPECT_EQ(g.requester, "foxglove client 7 via pogo-foxglove-bridge (pid 1 on vm)");
  // The tools' words and a list position are taken too; an emergency stop needs no position.
  EXPECT_EQ(refusal(d, R"({"vehicle_id": 2, "mode": "hover", "position_m": [0, 0, 0.3]})"), "ACCEPTED");
  GoalDesk e(on());
  const auto stop = e.take(7, R"({"vehicle_id": 2, "mode": "GOAL_EMERGENCY_STOP"})", 0, 2, "b");
  ASSERT_TRUE(std::holds_alternative<graph::Goal>(stop));
  EXPECT_EQ(std::get<graph::Goal>(stop).mode, graph::GoalMode::kEmergencyStop);
}

TEST(GoalDesk, AnythingButAGoalIsRefusedWithTheReasonAndNeverSent) {
  GoalDesk d(on());
  EXPECT_NE(refusal(d, "not json").find("a goal is a JSON object"), std::string::npos);
  EXPECT_NE(refusal(d, "[1]").find("a goal is a JSON object"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": [0, 0, 0.3], "speed": 2})").find("unknown field 'speed'"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"mode": "GOAL_HOVER"})").find("vehicle_id"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": -1, "mode": "GOAL_HOVER"})").find("vehicle_id"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 3, "mode": "GOAL_HOVER", "position_m": [0, 0, 0.3]})").find("control.vehicles"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": "GOAL_FLY"})").find("mode must be one of"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": 9})").find("mode must be one of"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": "GOAL_HOVER"})").find("position_m is needed to hover"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": [0, 0]})").find("position_m must be"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": [0, 0, "x"]})").find("finite"), std::string::npos);
  EXPECT_NE(refusal(d, R"({"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": [0, 0, 0.3], "yaw_rad": null})").find("yaw_rad"), std::string::npos);
  EXPECT_EQ(d.pending(), 0u);
  GoalDesk off(ControlParams{});
  EXPECT_NE(refusal(off, R"({"vehicle_id": 1, "mode": "GOAL_EMERGENCY_STOP"})").find("control.enabled"), std::string::npos);
}

TEST(GoalDesk, AGoalIsRepeatedUntilItsReplyWhichGoesToItsClientOnce) {
  GoalDesk d(on());
  ASSERT_TRUE(std::holds_alternative<graph::Goal>(d.take(7, R"({"vehicle_id": 1, "mode": "land"})", 0, 42, "b")));
  EXPECT_TRUE(d.due(kS / 4).empty());
  ASSERT_EQ(d.due(kS / 2).size(), 1u);  // again after repeat_s
  EXPECT_TRUE(d.due(kS / 2 + 1).empty());
  graph::CommandReply other;
  other.request_id = 41;  // someone else's request
  EXPECT_FALSE(d.on_reply(other));
  graph::CommandReply reply;
  reply.request_id = 42;
  reply.service = "pogo-controller";
  reply.outcome = graph::ReplyOutcome::kRefused;
  reply.reason = "vehicle 1 is not flying";
  const auto o = d.on_reply(reply);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->client, 7u);
  EXPECT_FALSE(o->accepted);
  EXPECT_EQ(o->message, "goal land for vehicle 1 refused by pogo-controller: vehicle 1 is not flying");
  EXPECT_FALSE(d.on_reply(reply));  // a repeated answer is not told again
  EXPECT_TRUE(d.due(10 * kS).empty());
}

TEST(GoalDesk, NoAnswerInTimeIsSaidToEachClientOnce) {
  GoalDesk d(on());
  ASSERT_TRUE(std::holds_alternative<graph::Goal>(d.take(7, R"({"vehicle_id": 1, "mode": "estop"})", 0, 1, "b")));
  ASSERT_TRUE(std::holds_alternative<graph::Goal>(d.take(8, R"({"vehicle_id": 1, "mode": "estop"})", kS, 2, "b")));
  EXPECT_EQ(d.due(kS).size(), 1u);  // the first again; the second was just written
  EXPECT_TRUE(d.expired(2 * kS).empty());
  const auto first = d.expired(3 * kS);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].client, 7u);
  EXPECT_NE(first[0].message.find("no controller answered"), std::string::npos);
  EXPECT_EQ(d.expired(4 * kS).size(), 1u);
  EXPECT_TRUE(d.expired(9 * kS).empty());
  EXPECT_EQ(d.pending(), 0u);
}

TEST(GoalDesk, AClientHasAtMostAFewGoalsUnanswered) {
  GoalDesk d(on());
  for (std::uint64_t i = 0; i < GoalDesk::kMaxPending; ++i) {
    ASSERT_TRUE(std::holds_alternative<graph::Goal>(d.take(7, R"({"vehicle_id": 1, "mode": "estop"})", 0, i + 1, "b")));
  }
  const auto r = d.take(7, R"({"vehicle_id": 1, "mode": "estop"})", 0, 99, "b");
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_NE(std::get<std::string>(r).find("waiting for the controller"), std::string::npos);
  EXPECT_TRUE(std::holds_alternative<graph::Goal>(d.take(8, R"({"vehicle_id": 1, "mode": "estop"})", 0, 100, "b")));  // another's own
}

TEST(GoalDesk, ParamsOutOfRangeAreRefused) {
  ControlParams p = on();
  p.answer_timeout_s = 0.1;
  EXPECT_THROW(GoalDesk{p}, std::invalid_argument);
}

}  // namespace
}  // namespace pogo::foxglove_bridge
