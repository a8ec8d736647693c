// Raw CDR publication on loopback: typed readers receive what a raw writer publishes, field by field and
// instance by instance (the key hash equals the typed writers'), with the source timestamp asked for.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/raw_reader.hpp"
#include "pogo/dds/raw_writer.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/msg/examples.hpp"
#include "topic_samples.hpp"

namespace pogo::dds {
namespace {

using namespace test;

std::string unique(const std::string& name) { return "test/raw_writer/" + name + "/" + std::to_string(::getpid()); }

template <class Pred>
bool eventually(Pred&& pred, double timeout_s = 10.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

KeyLayout layout_of(const std::string& idl_name, std::string_view type_name) {
  const auto layout = key_layout_from_idl(self_contained_idl(POGO_IDL_DIR, idl_name), type_name);
  if (!layout.ok()) throw std::runtime_error(layout.error().message);
  return *layout;
}

class RawWriterTest : public ::testing::Test {
 protected:
  Participant a{DdsConfig{}};
  Participant b{DdsConfig{}};
  Participant c{DdsConfig{}};  ///< typed writers: a participant holds raw or typed endpoints of a type, not both

  // The raw writer publishes the typed writer's bytes with the topic's own QoS profile (best-effort
  // streams are written repeatedly, as they are in the graph, until the reader has matched and heard one).
  template <class PubSub>
  void expect_typed_reader_receives(const TopicInfo& t, const std::string& idl_name, const typename PubSub::type& sample) {
    SCOPED_TRACE(std::string(t.type));
    const std::string topic = unique(std::string(t.name));
    RawWriter writer(a, topic, std::string(t.type), layout_of(idl_name, t.type), std::string(t.profile));
    Reader<PubSub> reader(b, topic, std::string(t.profile));
    const std::vector<std::uint8_t> cdr = serialized<PubSub>(sample);
    std::vector<typename PubSub::type> got;
    ASSERT_TRUE(eventually([&] {
      if (writer.matched() > 0) {
        EXPECT_TRUE(writer.write(cdr));
      }
      for (auto& s : reader.take_all()) got.push_back(s);
      return !got.empty();
    }));
    EXPECT_TRUE(got.front() == sample) << "the typed reader decodes every field as written";
    EXPECT_EQ(writer.failures(), 0u);
  }
};

TEST_F(RawWriterTest, EveryTopicTypeArrivesAtATypedReaderFieldByField) {
  // Every topic of the table, with its generated example (every field set to a value that shows a mistake).
  std::size_t topics = 0;
  for_each_topic([&](const auto& t) {
    using PubSub = typename std::decay_t<decltype(t)>::pubsub_type;
    const std::string type(t.type);
    expect_typed_reader_receives<PubSub>(t, type.substr(type.rfind(':') + 1), msg::example<typename PubSub::type>(1));
    ++topics;
  });
  EXPECT_EQ(topics, kAllTopics.size());
}

TEST_F(RawWriterTest, TwoVehiclesAreTwoInstancesAtATypedReader) {
  const std::string topic = unique("goal_instances");
  RawWriter writer(a, topic, "pogo::msg::Goal", layout_of("Goal", "pogo::msg::Goal"), "latched");
  ASSERT_TRUE(writer.write(serialized<msg::GoalPubSubType>(goal(1, 0.1))));
  ASSERT_TRUE(writer.write(serialized<msg::GoalPubSubType>(goal(2, 0.2))));
  ASSERT_TRUE(writer.write(serialized<msg::GoalPubSubType>(goal(1, 0.5))));
  // Latched (keep last 1 per instance, transient local): a late joiner gets the newest sample of each
  // instance, so equal key hashes would leave one sample.
  Reader<msg::GoalPubSubType> reader(b, topic, "latched");
  std::vector<msg::Goal> got;
  EXPECT_TRUE(eventually([&] {
    for (auto& s : reader.take_all()) got.push_back(s);
    return got.size() >= 2;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // nothing more comes
  for (auto& s : reader.take_all()) got.push_back(s);
  ASSERT_EQ(got.size(), 2u);
  std::sort(got.begin(), got.end(), [](const auto& x, const auto& y) { return x.vehicle_id() < y.vehicle_id(); });
  EXPECT_EQ(got[0].vehicle_id(), 1);
  EXPECT_EQ(got[0].position_m().z(), 0.5) << "the newest sample of vehicle 1 replaced the older one";
  EXPECT_EQ(got[1].vehicle_id(), 2);
  EXPECT_EQ(got[1].position_m().z(), 0.2);
}

// The instance a typed reader files a sample under is the same for a raw and a typed writer of it.
TEST_F(RawWriterTest, RawAndTypedWritersShareInstancesAtATypedReader) {
  const std::string topic = unique("status_instances");
  eprosima::fastdds::dds::TypeSupport type(new msg::ServiceStatusPubSubType());
  auto* reader = b.subscriber()->create_datareader_with_profile(b.topic(topic, type), "event");
  ASSERT_NE(reader, nullptr);
  Writer<msg::ServiceStatusPubSubType> typed(c, topic, "event");
  RawWriter raw(a, topic, "pogo::msg::ServiceStatus", layout_of("ServiceStatus", "pogo::msg::ServiceStatus"), "event");
  ASSERT_TRUE(eventually([&] { return typed.matched() == 1 && raw.matched() == 1; }));
  ASSERT_TRUE(typed.write(service_status("pogo-estimator")));
  ASSERT_TRUE(typed.write(service_status("pogo-controller")));
  ASSERT_TRUE(raw.write(serialized<msg::ServiceStatusPubSubType>(service_status("pogo-estimator"))));
  ASSERT_TRUE(raw.write(serialized<msg::ServiceStatusPubSubType>(service_status("pogo-recorder"))));
  std::map<std::string, std::set<eprosima::fastrtps::rtps::InstanceHandle_t>> handles;
  std::size_t samples = 0;
  ASSERT_TRUE(eventually([&] {
    msg::ServiceStatus s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      handles[s.instance().to_string()].insert(info.instance_handle);
      ++samples;
    }
    return samples == 4;
  }));
  ASSERT_EQ(handles.size(), 3u);
  EXPECT_EQ(handles["pogo-estimator"].size(), 1u) << "the raw and the typed estimator are one instance";
  EXPECT_NE(*handles["pogo-controller"].begin(), *handles["pogo-recorder"].begin());
  b.subscriber()->delete_datareader(reader);
}

TEST_F(RawWriterTest, TheSourceTimestampIsTheOneAskedFor) {
  const std::string topic = unique("stamp");
  RawWriter writer(a, topic, "pogo::msg::MocapPose", KeyLayout::leading_integer(2), "event");
  RawReader reader(b, topic, "pogo::msg::MocapPose", true, "event");
  ASSERT_TRUE(eventually([&] { return writer.matched() == 1; }));
  const std::vector<std::uint8_t> cdr = serialized<msg::MocapPosePubSubType>(mocap_pose(1));
  const std::int64_t stamp_ns = 1'600'000'000'987'654'321;
  ASSERT_TRUE(writer.write(cdr, stamp_ns));
  std::vector<RawSample> got;
  ASSERT_TRUE(eventually([&] {
    for (auto& s : reader.take_all()) got.push_back(s);
    return !got.empty();
  }));
  EXPECT_EQ(got[0].cdr, cdr);
  EXPECT_EQ(got[0].source_stamp_ns, stamp_ns);
}

TEST_F(RawWriterTest, MalformedSamplesAreRefusedAndCounted) {
  const std::string topic = unique("malformed");
  RawWriter writer(a, topic, "pogo::msg::MocapPose", KeyLayout::leading_integer(2), "event", 256);
  EXPECT_FALSE(writer.write(std::vector<std::uint8_t>{0, 1}));
  EXPECT_FALSE(writer.write(std::vector<std::uint8_t>{0, 1, 0, 0, 7})) << "cut inside the key";
  EXPECT_FALSE(writer.write(std::vector<std::uint8_t>(300, 0))) << "larger than max_bytes";
  EXPECT_FALSE(writer.write(serialized<msg::MocapPosePubSubType>(mocap_pose(1)), -1));
  EXPECT_EQ(writer.failures(), 4u);
  EXPECT_TRUE(writer.write(serialized<msg::MocapPosePubSubType>(mocap_pose(1))));
  EXPECT_THROW(RawWriter(a, unique("opaque"), "pogo::msg::MocapPose", KeyLayout::opaque(), "event"), std::invalid_argument);
  EXPECT_THROW(RawWriter(a, unique("profile"), "pogo::msg::MocapPose", KeyLayout::leading_integer(2), "no_such_profile"),
               std::runtime_error);
  // A participant with typed endpoints of the type cannot hold raw ones (they would share the typed code).
  Writer<msg::GoalPubSubType> typed(c, unique("typed_goal"), "event");
  EXPECT_THROW(RawWriter(c, unique("raw_goal"), "pogo::msg::Goal", KeyLayout::leading_integer(2), "event"), std::runtime_error);
  EXPECT_THROW(RawReader(c, unique("raw_goal"), "pogo::msg::Goal", true, "event"), std::runtime_error);
  // Nor the other way round: typed endpoints after raw ones of the type in one participant.
  RawReader raw_first(a, unique("raw_first"), "pogo::msg::ServiceStatus", true, "event");
  EXPECT_THROW((Reader<msg::ServiceStatusPubSubType>(a, unique("typed_after"), "event")), std::runtime_error);
  EXPECT_THROW((Writer<msg::ServiceStatusPubSubType>(a, unique("typed_after"), "event")), std::runtime_error);
  EXPECT_THROW(RawWriter(a, unique("malformed"), "pogo::msg::Goal", KeyLayout::leading_integer(2), "event"),
               std::runtime_error)
      << "the topic exists with another type";
}

}  // namespace
}  // namespace pogo::dds
