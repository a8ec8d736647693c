#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pogo/foxglove/server_messages.hpp"

namespace pogo::foxglove {
namespace {

using nlohmann::json;

TEST(FoxgloveServerMessages, ServerInfoAlwaysCarriesCapabilitiesAsAnArray) {
  // Lichtblick calls capabilities.includes(): a missing array breaks the client, so even none is [].
  const json j = json::parse(encode_server_info({"pogo", {}, {}, {}, "1234"}));
  EXPECT_EQ(j.at("op"), "serverInfo");
  EXPECT_EQ(j.at("name"), "pogo");
  ASSERT_TRUE(j.at("capabilities").is_array());
  EXPECT_TRUE(j.at("capabilities").empty());
  EXPECT_EQ(j.at("sessionId"), "1234");
  EXPECT_FALSE(j.contains("supportedEncodings"));
  EXPECT_FALSE(j.contains("metadata"));
}

TEST(FoxgloveServerMessages, ServerInfoWithEncodingsAndMetadata) {
  const json j = json::parse(encode_server_info({"pogo", {"clientPublish"}, {"json"}, {{"graph", "emulator"}}, "s"}));
  EXPECT_EQ(j.at("capabilities"), json::array({"clientPublish"}));
  EXPECT_EQ(j.at("supportedEncodings"), json::array({"json"}));
  EXPECT_EQ(j.at("metadata").at("graph"), "emulator");
}

TEST(FoxgloveServerMessages, AdvertiseCarriesTheSchemaAsText) {
  const Channel c{7, "pogo/state", "cdr", "pogo::msg::VehicleState", "module pogo { module msg { struct VehicleState { double x; }; }; };", "omgidl"};
  const json j = json::parse(encode_advertise(std::span(&c, 1)));
  EXPECT_EQ(j.at("op"), "advertise");
  ASSERT_EQ(j.at("channels").size(), 1u);
  const json& e = j.at("channels")[0];
  EXPECT_EQ(e.at("id"), 7);
  EXPECT_EQ(e.at("topic"), "pogo/state");
  EXPECT_EQ(e.at("encoding"), "cdr");
  EXPECT_EQ(e.at("schemaName"), "pogo::msg::VehicleState");
  EXPECT_EQ(e.at("schema"), c.schema);  // plain IDL, not base64
  EXPECT_EQ(e.at("schemaEncoding"), "omgidl");
}

TEST(FoxgloveServerMessages, UnadvertiseStatusAndRemoveStatus) {
  const std::uint32_t ids[] = {1, 2};
  EXPECT_EQ(json::parse(encode_unadvertise(ids)), json::parse(R"({"op":"unadvertise","channelIds":[1,2]})"));
  EXPECT_EQ(json::parse(encode_status(StatusLevel::kWarning, "slow", "drops")),
            json::parse(R"({"op":"status","level":1,"message":"slow","id":"drops"})"));
  EXPECT_FALSE(json::parse(encode_status(StatusLevel::kError, "bad")).contains("id"));
  const std::string sids[] = {"drops"};
  EXPECT_EQ(json::parse(encode_remove_status(sids)), json::parse(R"({"op":"removeStatus","statusIds":["drops"]})"));
}

TEST(FoxgloveServerMessages, AStatusOfBytesThatAreNotUtf8StillEncodes) {
  const std::string bad = std::string("op \xff\xfe") + "x";
  const json j = json::parse(encode_status(StatusLevel::kError, bad));
  EXPECT_NE(j.at("message").get<std::string>().find("x"), std::string::npos);
}

TEST(FoxgloveServerMessages, MessageDataIsOpcodeSubscriptionStampPayloadLittleEndian) {
  const std::uint8_t payload[] = {0x00, 0x01, 0x00, 0x00, 0xAB};
  const auto f = encode_message_data(0x01020304u, 0x1122334455667788ull, payload);
  const std::vector<std::uint8_t> want = {0x01, 0x04, 0x03, 0x02, 0x01, 0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11,
                                          0x00, 0x01, 0x00, 0x00, 0xAB};
  EXPECT_EQ(f, want);
  const auto back = decode_server_binary(f);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(std::get<MessageData>(*back), (MessageData{0x01020304u, 0x1122334455667788ull, {0x00, 0x01, 0x00, 0x00, 0xAB}}));
}

TEST(FoxgloveServerMessages, BinaryDecoderRefusesWhatIsShortOrUnknown) {
  EXPECT_EQ(decode_server_binary({}).error().code, proto::Errc::kTruncated);
  const std::vector<std::uint8_t> short_data = {0x01, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(decode_server_binary(short_data).error().code, proto::Errc::kTruncated);
  const std::vector<std::uint8_t> time = {0x02, 1, 0, 0, 0, 0, 0, 0, 0};
  ASSERT_TRUE(decode_server_binary(time).ok());
  EXPECT_EQ(std::get<TimeMessage>(*decode_server_binary(time)).timestamp_ns, 1u);
  const std::vector<std::uint8_t> long_time = {0x02, 1, 0, 0, 0, 0, 0, 0, 0, 9};
  EXPECT_EQ(decode_server_binary(long_time).error().code, proto::Errc::kBadValue);
  const std::vector<std::uint8_t> unknown = {0x7f};
  EXPECT_EQ(decode_server_binary(unknown).error().code, proto::Errc::kUnknownType);
}

}  // namespace
}  // namespace pogo::foxglove

namespace pogo::foxglove {
namespace {

TEST(ServerMessages, AMessageDatasTimestampIsReadWithoutItsPayload) {
  const std::vector<std::uint8_t> payload{1, 2, 3};
  EXPECT_EQ(message_data_timestamp(encode_message_data(7, 123456789012345ULL, payload)), 123456789012345ULL);
  const auto frame = encode_message_data(7, 5, payload);
  EXPECT_FALSE(message_data_timestamp(std::span(frame).first(12)));  // shorter than its header
  std::vector<std::uint8_t> other = frame;
  other[0] = 0x02;  // another opcode
  EXPECT_FALSE(message_data_timestamp(other));
  EXPECT_FALSE(message_data_timestamp({}));
}

}  // namespace
}  // namespace pogo::foxglove
