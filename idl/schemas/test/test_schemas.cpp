#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <pogo/msg/CommandReplyPubSubTypes.h>
#include <pogo/msg/ControlCommandPubSubTypes.h>
#include <pogo/msg/EmulatorControlPubSubTypes.h>
#include <pogo/msg/EmulatorTruthPubSubTypes.h>
#include <pogo/msg/GoalPubSubTypes.h>
#include <pogo/msg/MocapPosePubSubTypes.h>
#include <pogo/msg/RadioLinkStatusPubSubTypes.h>
#include <pogo/msg/ServiceStatusPubSubTypes.h>
#include <pogo/msg/VehicleStatePubSubTypes.h>

#include "pogo/dds/topics.hpp"
#include "pogo/schemas/schemas.hpp"

namespace {

using pogo::schemas::TypeSchema;

TEST(Schemas, EveryTopicTypeHasASchema) {
  for (const auto& topic : pogo::dds::kAllTopics) {
    const TypeSchema* schema = pogo::schemas::find(topic.type);
    ASSERT_NE(schema, nullptr) << topic.name << ": no schema for " << topic.type;
    EXPECT_EQ(schema->type_name, topic.type);
    EXPECT_FALSE(schema->idl_text.empty()) << topic.type;
  }
}

TEST(Schemas, AllAreExactlyTheTopicTypes) {
  std::set<std::string> topic_types;
  for (const auto& topic : pogo::dds::kAllTopics) topic_types.emplace(topic.type);
  std::set<std::string> schema_types;
  for (const auto& schema : pogo::schemas::all()) {
    EXPECT_TRUE(schema_types.emplace(schema.type_name).second) << "twice: " << schema.type_name;
  }
  EXPECT_EQ(schema_types, topic_types);
}

TEST(Schemas, TextIsSelfContainedIdl) {
  for (const auto& schema : pogo::schemas::all()) {
    EXPECT_EQ(schema.idl_text.find('#'), std::string_view::npos) << schema.type_name << ":\n" << schema.idl_text;
    const std::string simple{schema.type_name.substr(schema.type_name.rfind(':') + 1)};
    EXPECT_NE(schema.idl_text.find("struct " + simple + " {"), std::string_view::npos) << schema.type_name;
  }
  // Common.idl inlined, once.
  const std::string_view pose = pogo::schemas::find("pogo::msg::MocapPose")->idl_text;
  for (const char* part : {"struct Provenance {", "struct Vector3 {", "struct Quaternion {"}) {
    const auto at = pose.find(part);
    EXPECT_NE(at, std::string_view::npos) << part;
    EXPECT_EQ(pose.find(part, at + 1), std::string_view::npos) << part << " twice";
  }
}

TEST(Schemas, KeyedMatchesTheGeneratedTypes) {
  std::vector<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>> types;
  types.push_back(std::make_unique<pogo::msg::MocapPosePubSubType>());
  types.push_back(std::make_unique<pogo::msg::VehicleStatePubSubType>());
  types.push_back(std::make_unique<pogo::msg::ControlCommandPubSubType>());
  types.push_back(std::make_unique<pogo::msg::GoalPubSubType>());
  types.push_back(std::make_unique<pogo::msg::RadioLinkStatusPubSubType>());
  types.push_back(std::make_unique<pogo::msg::EmulatorTruthPubSubType>());
  types.push_back(std::make_unique<pogo::msg::EmulatorControlPubSubType>());
  types.push_back(std::make_unique<pogo::msg::ServiceStatusPubSubType>());
  types.push_back(std::make_unique<pogo::msg::CommandReplyPubSubType>());
  ASSERT_EQ(types.size(), pogo::schemas::all().size()) << "a topic type is missing from this test";
  for (const auto& type : types) {
    const TypeSchema* schema = pogo::schemas::find(type->getName());
    ASSERT_NE(schema, nullptr) << type->getName();
    EXPECT_EQ(schema->keyed, type->m_isGetKeyDefined) << type->getName();
  }
}

TEST(Schemas, UnknownNamesGiveNullptr) {
  EXPECT_EQ(pogo::schemas::find(""), nullptr);
  EXPECT_EQ(pogo::schemas::find("MocapPose"), nullptr);              // not scoped
  EXPECT_EQ(pogo::schemas::find("pogo::msg::Vector3"), nullptr);     // a member type, not a topic type
  EXPECT_EQ(pogo::schemas::find("pogo::msg::MocapPoseX"), nullptr);
}

}  // namespace
