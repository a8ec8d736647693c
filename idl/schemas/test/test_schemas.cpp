#include <gtest/gtest.h>

#include <memory>
#include <type_traits>
#include <set>
#include <string>
#include <vector>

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
  // Every topic's own type from the topic table: a new topic is checked without touching this test.
  std::set<std::string> checked;
  pogo::dds::for_each_topic([&](const auto& topic) {
    const typename std::decay_t<decltype(topic)>::pubsub_type type;
    const TypeSchema* schema = pogo::schemas::find(type.getName());
    ASSERT_NE(schema, nullptr) << type.getName();
    EXPECT_EQ(schema->keyed, type.m_isGetKeyDefined) << type.getName();
    checked.emplace(type.getName());
  });
  EXPECT_EQ(checked.size(), pogo::schemas::all().size()) << "a schema of no topic";
}

TEST(Schemas, UnknownNamesGiveNullptr) {
  EXPECT_EQ(pogo::schemas::find(""), nullptr);
  EXPECT_EQ(pogo::schemas::find("MocapPose"), nullptr);              // not scoped
  EXPECT_EQ(pogo::schemas::find("pogo::msg::Vector3"), nullptr);     // a member type, not a topic type
  EXPECT_EQ(pogo::schemas::find("pogo::msg::MocapPoseX"), nullptr);
}

}  // namespace
