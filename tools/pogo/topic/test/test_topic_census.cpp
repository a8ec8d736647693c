#include <gtest/gtest.h>

#include "pogo/dds/topics.hpp"
#include "pogo/topic/topic_census.hpp"

namespace pogo::cli {
namespace {

const TopicCensus::Guid kA{1};
const TopicCensus::Guid kB{2};

const TopicCensus::Row& row(const std::vector<TopicCensus::Row>& rows, const std::string& topic) {
  for (const auto& r : rows) {
    if (r.topic == topic) return r;
  }
  throw std::runtime_error("no row " + topic);
}

TEST(TopicCensus, EveryProjectTopicIsListedFirstEvenUnused) {
  const auto rows = TopicCensus().rows();
  ASSERT_EQ(rows.size(), pogo::dds::kAllTopics.size());
  EXPECT_EQ(rows[0].topic, "pogo/mocap/pose");
  for (const auto& r : rows) {
    EXPECT_TRUE(r.project);
    EXPECT_EQ(r.writers + r.readers, 0u);
  }
}

TEST(TopicCensus, CountsDistinctLiveEndpointsPerSide) {
  TopicCensus c;
  c.update(TopicCensus::Side::kWriter, "pogo/state", "pogo::msg::VehicleState", kA, true);
  c.update(TopicCensus::Side::kWriter, "pogo/state", "pogo::msg::VehicleState", kA, true);  // announced again
  c.update(TopicCensus::Side::kReader, "pogo/state", "pogo::msg::VehicleState", kA, true);
  c.update(TopicCensus::Side::kReader, "pogo/state", "pogo::msg::VehicleState", kB, true);
  c.update(TopicCensus::Side::kReader, "pogo/state", "pogo::msg::VehicleState", kA, false);  // that reader left
  const auto& r = row(c.rows(), "pogo/state");
  EXPECT_EQ(r.writers, 1u);
  EXPECT_EQ(r.readers, 1u);
  EXPECT_EQ(r.profile, "stream");
  EXPECT_EQ(c.writers("pogo/state"), 1u);
  EXPECT_EQ(c.writers("pogo/state/frame"), 0u);
  c.update(TopicCensus::Side::kWriter, "pogo/state", "pogo::msg::VehicleState", kA, false);
  EXPECT_EQ(c.writers("pogo/state"), 0u);
}

TEST(TopicCensus, ForeignTopicsFollowAndAMismatchedTypeShows) {
  TopicCensus c;
  c.update(TopicCensus::Side::kWriter, "rt/chatter", "std_msgs::msg::dds_::String_", kA, true);
  c.update(TopicCensus::Side::kReader, "pogo/goal", "pogo::msg::Goal", kA, true);
  c.update(TopicCensus::Side::kWriter, "pogo/goal", "other::Goal", kB, true);
  const auto rows = c.rows();
  ASSERT_EQ(rows.size(), pogo::dds::kAllTopics.size() + 1);
  EXPECT_EQ(rows.back().topic, "rt/chatter");
  EXPECT_FALSE(rows.back().project);
  EXPECT_EQ(row(rows, "pogo/goal").type, "other::Goal | pogo::msg::Goal");
  EXPECT_NE(format_census(rows).find("(not a project topic)"), std::string::npos);
}

}  // namespace
}  // namespace pogo::cli
