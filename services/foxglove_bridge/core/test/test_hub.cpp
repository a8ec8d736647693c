#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pogo/foxglove/client_messages.hpp"
#include "pogo/foxglove_bridge/hub.hpp"

namespace pogo::foxglove_bridge {
namespace {

using nlohmann::json;
namespace fg = pogo::foxglove;

HubParams params(std::size_t queue_bytes = 64 * 1024) {
  HubParams p;
  p.name = "pogodrone";
  p.session_id = "s1";
  p.queue_bytes = queue_bytes;
  p.drop_notice_interval_ns = 1'000'000'000;
  p.max_clients = 4;
  return p;
}

ChannelSpec spec(const std::string& topic, bool best_effort = true) {
  return {topic, "pogo::msg::T", "module pogo { module msg { struct T { double x; }; }; };", best_effort};
}

// Every frame queued for the client, as JSON (text) or Message Data (binary).
struct Drained {
  std::vector<json> texts;
  std::vector<fg::MessageData> data;
  std::vector<json> statuses() const {
    std::vector<json> s;
    for (const auto& t : texts) {
      if (t.at("op") == "status") s.push_back(t);
    }
    return s;
  }
};

Drained drain(Hub& hub, ClientId c) {
  Drained d;
  while (auto f = hub.pop(c)) {
    if (f->text) {
      d.texts.push_back(json::parse(std::string(f->bytes.begin(), f->bytes.end())));
    } else {
      const auto m = fg::decode_server_binary(f->bytes);
      EXPECT_TRUE(m.ok());
      if (m.ok()) d.data.push_back(std::get<fg::MessageData>(*m));
    }
  }
  return d;
}

std::string subscribe_text(std::uint32_t sub, std::uint32_t channel) {
  return fg::encode_client_text(fg::Subscribe{{{sub, channel}}});
}

const std::vector<std::uint8_t> kPayload = {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4};

TEST(FoxgloveHub, ANewClientGetsServerInfoThenEveryChannel) {
  Hub hub(params());
  const auto empty = hub.connect();
  ASSERT_TRUE(empty);
  const auto d0 = drain(hub, *empty);
  ASSERT_EQ(d0.texts.size(), 1u);  // no channel yet: no advertise
  EXPECT_EQ(d0.texts[0].at("op"), "serverInfo");
  EXPECT_EQ(d0.texts[0].at("sessionId"), "s1");
  EXPECT_TRUE(d0.texts[0].at("capabilities").is_array());

  const ChannelId a = hub.add_channel(spec("pogo/state"));
  const ChannelId b = hub.add_channel(spec("pogo/goal", false));
  EXPECT_NE(a, b);
  EXPECT_EQ(hub.add_channel(spec("pogo/state")), a);  // offered already: the same channel, nothing said again
  const auto d1 = drain(hub, *empty);
  ASSERT_EQ(d1.texts.size(), 2u);
  EXPECT_EQ(d1.texts[0].at("channels")[0].at("topic"), "pogo/state");
  EXPECT_EQ(d1.texts[0].at("channels")[0].at("schemaEncoding"), "omgidl");
  EXPECT_EQ(d1.texts[0].at("channels")[0].at("encoding"), "cdr");

  const auto late = hub.connect();
  const auto d2 = drain(hub, *late);
  ASSERT_EQ(d2.texts.size(), 2u);
  EXPECT_EQ(d2.texts[1].at("op"), "advertise");
  EXPECT_EQ(d2.texts[1].at("channels").size(), 2u);
}

TEST(FoxgloveHub, ASubscriberGetsTheSampleUnderItsSubscriptionWithTheSourceStamp) {
  Hub hub(params());
  const ChannelId ch = hub.add_channel(spec("pogo/state"));
  const auto sub = *hub.connect();
  const auto other = *hub.connect();
  drain(hub, sub);
  drain(hub, other);
  hub.on_text(sub, subscribe_text(42, ch), 0);
  EXPECT_EQ(hub.publish(ch, 123'456'789, kPayload, 0), 1u);
  const auto d = drain(hub, sub);
  ASSERT_EQ(d.data.size(), 1u);
  EXPECT_EQ(d.data[0].subscription_id, 42u);
  EXPECT_EQ(d.data[0].timestamp_ns, 123'456'789u);
  EXPECT_EQ(d.data[0].payload, kPayload);  // the sample's own CDR bytes, encapsulation header kept
  EXPECT_TRUE(d.texts.empty());
  EXPECT_FALSE(hub.has_frames(other));
  EXPECT_EQ(hub.stats(sub).subscriptions, 1u);

  hub.on_text(sub, fg::encode_client_text(fg::Unsubscribe{{42}}), 0);
  EXPECT_EQ(hub.publish(ch, 1, kPayload, 0), 0u);
  EXPECT_FALSE(hub.has_frames(sub));
}

TEST(FoxgloveHub, SubscriptionsThatCannotBeAreRefusedWithTheirReason) {
  Hub hub(params());
  const ChannelId ch = hub.add_channel(spec("pogo/state"));
  const auto c = *hub.connect();
  drain(hub, c);
  hub.on_text(c, subscribe_text(1, 999), 0);
  hub.on_text(c, subscribe_text(2, ch), 0);
  hub.on_text(c, subscribe_text(2, ch), 0);  // the id again
  hub.on_text(c, subscribe_text(3, ch), 0);  // the channel again
  hub.on_text(c, fg::encode_client_text(fg::Unsubscribe{{77}}), 0);
  const auto s = drain(hub, c).statuses();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].at("level"), 1);
  EXPECT_NE(s[0].at("message").get<std::string>().find("channel 999 is not advertised"), std::string::npos);
  EXPECT_EQ(s[1].at("level"), 2);
  EXPECT_NE(s[1].at("message").get<std::string>().find("already in use"), std::string::npos);
  EXPECT_NE(s[2].at("message").get<std::string>().find("already subscribed as 2"), std::string::npos);
  EXPECT_NE(s[3].at("message").get<std::string>().find("subscription 77"), std::string::npos);
  EXPECT_EQ(hub.stats(c).refused, 4u);
  EXPECT_EQ(hub.stats(c).subscriptions, 1u);  // the one good subscription stands
}

TEST(FoxgloveHub, GarbageIsAnErrorStatusAndTheClientGoesOn) {
  Hub hub(params());
  const ChannelId ch = hub.add_channel(spec("pogo/state"));
  const auto c = *hub.connect();
  drain(hub, c);
  hub.on_text(c, "{not json", 0);
  hub.on_text(c, R"({"op":"getParameters","parameterNames":[]})", 0);
  hub.on_text(c, R"({"op":"advertise","channels":[]})", 0);
  const std::uint8_t bin[] = {0x01, 0, 0, 0, 0, 9};
  hub.on_binary(c, bin, 0);
  hub.on_binary(c, {}, 0);
  const auto s = drain(hub, c).statuses();
  ASSERT_EQ(s.size(), 5u);
  for (const auto& st : s) EXPECT_EQ(st.at("level"), 2) << st.dump();
  EXPECT_NE(s[0].at("message").get<std::string>().find("not JSON"), std::string::npos);
  EXPECT_NE(s[1].at("message").get<std::string>().find("getParameters"), std::string::npos);
  EXPECT_NE(s[2].at("message").get<std::string>().find("clientPublish"), std::string::npos);
  hub.on_text(c, subscribe_text(1, ch), 0);
  EXPECT_EQ(hub.publish(ch, 1, kPayload, 0), 1u);
}

TEST(FoxgloveHub, ASlowClientLosesItsOldestMessagesWithinItsBoundAndIsToldOnce) {
  Hub hub(params(64 * 1024));
  const ChannelId ch = hub.add_channel(spec("pogo/state"));
  const auto slow = *hub.connect();
  const auto fast = *hub.connect();
  hub.on_text(slow, subscribe_text(1, ch), 0);
  hub.on_text(fast, subscribe_text(1, ch), 0);
  drain(hub, slow);
  drain(hub, fast);
  const std::vector<std::uint8_t> kb(1000, 7);
  std::size_t fast_got = 0;
  for (int i = 0; i < 1000; ++i) {
    hub.publish(ch, i, kb, i * 1'000'000);  // 1 s of samples at 1 kHz
    EXPECT_LE(hub.stats(slow).queued_bytes, 64u * 1024u + 2000u);
    fast_got += drain(hub, fast).data.size();
  }
  EXPECT_EQ(fast_got, 1000u);  // the other client lost nothing
  EXPECT_EQ(hub.stats(fast).messages_dropped, 0u);
  const auto st = hub.stats(slow);
  EXPECT_GT(st.messages_dropped, 900u);
  const auto d = drain(hub, slow);
  EXPECT_EQ(d.data.size() + st.messages_dropped, 1000u);
  EXPECT_EQ(d.data.back().timestamp_ns, 999u);  // the newest kept, the oldest lost
  EXPECT_GT(d.data.front().timestamp_ns, 900u);
  const auto s = d.statuses();
  ASSERT_EQ(s.size(), 1u);  // within one notice interval: said once
  EXPECT_EQ(s[0].at("level"), 1);
  EXPECT_EQ(s[0].at("id"), "pogo-dropped");
  EXPECT_NE(s[0].at("message").get<std::string>().find("messages dropped"), std::string::npos);

  // Still slow a second later: told again, with the count since.
  for (int i = 0; i < 200; ++i) hub.publish(ch, 1000 + i, kb, 1'500'000'000 + i);
  const auto again = drain(hub, slow).statuses();
  ASSERT_EQ(again.size(), 1u);
}

TEST(FoxgloveHub, BestEffortMessagesGoBeforeReliableOnes) {
  Hub hub(params(64 * 1024));
  const ChannelId fast_topic = hub.add_channel(spec("pogo/radio/telemetry", true));
  const ChannelId goal = hub.add_channel(spec("pogo/goal", false));
  const auto c = *hub.connect();
  hub.on_text(c, subscribe_text(1, fast_topic), 0);
  hub.on_text(c, subscribe_text(2, goal), 0);
  drain(hub, c);
  const std::vector<std::uint8_t> kb(1000, 7);
  for (int i = 0; i < 10; ++i) hub.publish(goal, i, kb, 0);
  for (int i = 0; i < 500; ++i) hub.publish(fast_topic, i, kb, 0);
  const auto d = drain(hub, c);
  std::size_t goals = 0;
  for (const auto& m : d.data) goals += m.subscription_id == 2;
  EXPECT_EQ(goals, 10u);
  EXPECT_GT(hub.stats(c).messages_dropped, 400u);
}

TEST(FoxgloveHub, AChannelWhoseWritersAreGoneIsUnadvertisedAndItsQueueEmptied) {
  Hub hub(params());
  const ChannelId ch = hub.add_channel(spec("pogo/state"));
  const auto c = *hub.connect();
  hub.on_text(c, subscribe_text(5, ch), 0);
  drain(hub, c);
  hub.publish(ch, 1, kPayload, 0);
  hub.remove_channel("pogo/state");
  const auto d = drain(hub, c);
  EXPECT_TRUE(d.data.empty());  // not delivered under a subscription that has ended
  ASSERT_EQ(d.texts.size(), 1u);
  EXPECT_EQ(d.texts[0].at("op"), "unadvertise");
  EXPECT_EQ(d.texts[0].at("channelIds"), json::array({ch}));
  EXPECT_EQ(hub.stats(c).subscriptions, 0u);
  EXPECT_EQ(hub.publish(ch, 2, kPayload, 0), 0u);
  EXPECT_FALSE(hub.channel_of("pogo/state"));
  // Back again: a new channel id (a client may still hold the old one).
  EXPECT_NE(hub.add_channel(spec("pogo/state")), ch);
}

TEST(FoxgloveHub, AFloodOfBadMessagesQueuesABoundedNumberOfStatuses) {
  Hub hub(params());
  const auto c = *hub.connect();
  drain(hub, c);
  for (int i = 0; i < 100'000; ++i) hub.on_text(c, "garbage", i);
  EXPECT_LE(hub.stats(c).queued_bytes, 64u * 1024u);
  EXPECT_EQ(hub.stats(c).refused, 100'000u);
  EXPECT_GT(hub.stats(c).statuses_dropped, 99'000u);
  EXPECT_LE(drain(hub, c).statuses().size(), 32u);
}

TEST(FoxgloveHub, ClientsBeyondTheLimitAreRefusedAndAGoneClientIsForgotten) {
  Hub hub(params());
  std::vector<ClientId> ids;
  for (int i = 0; i < 4; ++i) ids.push_back(*hub.connect());
  EXPECT_FALSE(hub.connect());
  hub.disconnect(ids[0]);
  EXPECT_FALSE(hub.pop(ids[0]));
  hub.on_text(ids[0], "garbage", 0);  // a late frame of a gone client: nothing
  EXPECT_TRUE(hub.connect());
}

TEST(FoxgloveHub, ParametersOutOfRangeAreRefusedNamingThem) {
  HubParams p = params();
  p.queue_bytes = 10;
  EXPECT_THROW({ Hub h(p); }, std::invalid_argument);
  p = params();
  p.name.clear();
  EXPECT_THROW({ Hub h(p); }, std::invalid_argument);
}

}  // namespace
}  // namespace pogo::foxglove_bridge

namespace pogo::foxglove_bridge {
namespace {

TEST(FoxgloveHub, ALateSubscriberToALatchedChannelGetsTheLastSampleOfEachInstance) {
  Hub hub(params());
  ChannelSpec goal = spec("pogo/goal", false);
  goal.latched = true;
  const ChannelId ch = hub.add_channel(goal);
  const ChannelId stream = hub.add_channel(spec("pogo/state"));
  const std::vector<std::uint8_t> v1a = {0, 1, 0, 0, 1}, v1b = {0, 1, 0, 0, 2}, v2 = {0, 1, 0, 0, 3};
  hub.publish(ch, 10, v1a, 0, "vehicle 1");
  hub.publish(ch, 20, v1b, 0, "vehicle 1");  // replaces vehicle 1's
  hub.publish(ch, 15, v2, 0, "vehicle 2");
  hub.publish(stream, 5, kPayload, 0);       // not latched: gone for whoever was not subscribed
  const auto c = *hub.connect();
  drain(hub, c);
  hub.on_text(c, subscribe_text(3, ch), 0);
  hub.on_text(c, subscribe_text(4, stream), 0);
  const auto d = drain(hub, c);
  ASSERT_EQ(d.data.size(), 2u);
  // One each, the newest of vehicle 1 (instances come in the order of their keys).
  EXPECT_EQ(d.data[0].payload, v1b);
  EXPECT_EQ(d.data[1].payload, v2);
  for (const auto& m : d.data) EXPECT_EQ(m.subscription_id, 3u);
  hub.remove_channel("pogo/goal");
  const ChannelId again = hub.add_channel(goal);
  hub.on_text(c, subscribe_text(5, again), 0);
  EXPECT_TRUE(drain(hub, c).data.empty());  // a topic that came back starts with nothing of its old writers
}

}  // namespace
}  // namespace pogo::foxglove_bridge

namespace pogo::foxglove_bridge {
namespace {

TEST(FoxgloveHub, ARateLimitedChannelForwardsAtMostItsRateOfEachInstance) {
  Hub hub(params(1 << 20));
  ChannelSpec telemetry = spec("pogo/radio/telemetry");
  telemetry.max_rate_hz = 30.0;
  const ChannelId ch = hub.add_channel(telemetry);
  const auto c = *hub.connect();
  hub.on_text(c, subscribe_text(1, ch), 0);
  drain(hub, c);
  // 100 Hz for each of two vehicles for 1 s.
  for (int i = 0; i < 100; ++i) {
    hub.publish(ch, i * 10'000'000LL, kPayload, 0, "vehicle 1");
    hub.publish(ch, i * 10'000'000LL + 3'000'000, kPayload, 0, "vehicle 2");
  }
  const auto d = drain(hub, c);
  // The first sample of each 33.3 ms interval: every fourth one at 100 Hz, 25 a second per vehicle.
  EXPECT_EQ(d.data.size(), 50u);
  EXPECT_EQ(hub.rate_limited(), 150u);
  // A stamp that went back starts the interval again (a restarted writer is not silenced).
  EXPECT_EQ(hub.publish(ch, 0, kPayload, 0, "vehicle 1"), 1u);
  ChannelSpec bad = spec("pogo/x");
  bad.max_rate_hz = -1.0;
  EXPECT_THROW(hub.add_channel(bad), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::foxglove_bridge

namespace pogo::foxglove_bridge {
namespace {

HubParams publishing() {
  HubParams p = params();
  p.client_publish = true;
  p.publish_topics = {"pogo/goal/request"};
  return p;
}

std::vector<std::uint8_t> message_data(std::uint32_t channel, const std::string& text) {
  return fg::encode_client_binary(fg::ClientMessageData{channel, std::vector<std::uint8_t>(text.begin(), text.end())});
}

std::string advertise_text(std::uint32_t id, const std::string& topic, const std::string& encoding = "json") {
  return fg::encode_client_text(fg::ClientAdvertise{{{id, topic, encoding, "pogo::msg::Goal", std::nullopt, std::nullopt}}});
}

TEST(HubPublishing, OffByDefaultEveryPublishIsRefusedAndNoCapabilityOffered) {
  Hub hub(params());
  const ClientId c = *hub.connect();
  hub.on_text(c, advertise_text(1, "pogo/goal/request"), 0);
  hub.on_binary(c, message_data(1, "{}"), 0);
  const auto d = drain(hub, c);
  EXPECT_EQ(d.texts.front().at("capabilities"), json::array());
  EXPECT_FALSE(d.texts.front().contains("supportedEncodings"));
  ASSERT_EQ(d.statuses().size(), 2u);
  for (const auto& s : d.statuses()) EXPECT_NE(s.at("message").get<std::string>().find("control.enabled is off"), std::string::npos);
  EXPECT_TRUE(hub.take_published().empty());
}

TEST(HubPublishing, WhenOnOnlyTheGoalTopicInJsonOnAnAdvertisedChannelIsHandedOn) {
  Hub hub(publishing());
  const ClientId c = *hub.connect();
  const ClientId other = *hub.connect();
  const auto info = drain(hub, c).texts.front();
  EXPECT_EQ(info.at("capabilities"), json::array({"clientPublish"}));
  EXPECT_EQ(info.at("supportedEncodings"), json::array({"json"}));
  hub.on_text(c, advertise_text(1, "pogo/goal/request"), 0);
  hub.on_text(c, advertise_text(2, "pogo/emulator/control"), 0);      // not a topic the view may publish
  hub.on_text(c, advertise_text(3, "pogo/goal/request", "cdr"), 0);   // not json
  hub.on_text(c, advertise_text(1, "pogo/goal/request"), 0);          // the id again
  hub.on_binary(c, message_data(1, R"({"vehicle_id": 1})"), 0);
  hub.on_binary(c, message_data(2, "{}"), 0);                         // refused above: not advertised
  hub.on_binary(other, message_data(1, "{}"), 0);                     // another client's channel id
  const auto published = hub.take_published();
  ASSERT_EQ(published.size(), 1u);
  EXPECT_EQ(published[0].client, c);
  EXPECT_EQ(published[0].topic, "pogo/goal/request");
  EXPECT_EQ(std::string(published[0].payload.begin(), published[0].payload.end()), R"({"vehicle_id": 1})");
  const auto statuses = drain(hub, c).statuses();
  ASSERT_EQ(statuses.size(), 4u);
  EXPECT_NE(statuses[0].at("message").get<std::string>().find("may publish only on pogo/goal/request"), std::string::npos);
  EXPECT_NE(statuses[1].at("message").get<std::string>().find("this server takes json"), std::string::npos);
  EXPECT_NE(statuses[2].at("message").get<std::string>().find("already advertised"), std::string::npos);
  EXPECT_NE(statuses[3].at("message").get<std::string>().find("has not advertised"), std::string::npos);
  EXPECT_EQ(drain(hub, other).statuses().size(), 1u);
  hub.on_text(c, fg::encode_client_text(fg::ClientUnadvertise{{1}}), 0);
  hub.on_binary(c, message_data(1, "{}"), 0);
  EXPECT_TRUE(hub.take_published().empty());
}

TEST(HubPublishing, TellSaysItToThatClientOnlyAtItsLevel) {
  Hub hub(publishing());
  const ClientId a = *hub.connect(), b = *hub.connect();
  drain(hub, a);
  drain(hub, b);
  hub.tell(a, true, "goal accepted", 0);
  hub.tell(a, false, "goal refused", 0);
  hub.tell(99, true, "nobody", 0);
  const auto s = drain(hub, a).statuses();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].at("level"), 0);
  EXPECT_EQ(s[1].at("level"), 2);
  EXPECT_TRUE(drain(hub, b).statuses().empty());
}

}  // namespace
}  // namespace pogo::foxglove_bridge
