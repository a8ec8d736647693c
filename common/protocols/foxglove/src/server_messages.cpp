#include "pogo/foxglove/server_messages.hpp"

#include "json_text.hpp"
#include "pogo/protocols/bytes.hpp"

namespace pogo::foxglove {

using nlohmann::json;

std::string encode_server_info(const ServerInfo& info) {
  json j = {{"op", "serverInfo"}, {"name", info.name}, {"capabilities", json::array()}};
  for (const auto& c : info.capabilities) j["capabilities"].push_back(c);
  if (!info.supported_encodings.empty()) j["supportedEncodings"] = info.supported_encodings;
  if (!info.metadata.empty()) {
    json m = json::object();
    for (const auto& [k, v] : info.metadata) m[k] = v;
    j["metadata"] = std::move(m);
  }
  if (!info.session_id.empty()) j["sessionId"] = info.session_id;
  return detail::dump(j);
}

std::string encode_advertise(std::span<const Channel> channels) {
  json list = json::array();
  for (const auto& c : channels) {
    json e = {{"id", c.id}, {"topic", c.topic}, {"encoding", c.encoding}, {"schemaName", c.schema_name}, {"schema", c.schema}};
    if (!c.schema_encoding.empty()) e["schemaEncoding"] = c.schema_encoding;
    list.push_back(std::move(e));
  }
  return detail::dump(json{{"op", "advertise"}, {"channels", std::move(list)}});
}

std::string encode_unadvertise(std::span<const std::uint32_t> channel_ids) {
  return detail::dump(json{{"op", "unadvertise"}, {"channelIds", std::vector<std::uint32_t>(channel_ids.begin(), channel_ids.end())}});
}

std::string encode_status(StatusLevel level, std::string_view message, std::string_view id) {
  json j = {{"op", "status"}, {"level", static_cast<int>(level)}, {"message", std::string(message)}};
  if (!id.empty()) j["id"] = std::string(id);
  return detail::dump(j);
}

std::string encode_remove_status(std::span<const std::string> status_ids) {
  return detail::dump(json{{"op", "removeStatus"}, {"statusIds", std::vector<std::string>(status_ids.begin(), status_ids.end())}});
}

std::vector<std::uint8_t> encode_message_data(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                              std::span<const std::uint8_t> payload) {
  proto::ByteWriter w;
  w.le(static_cast<std::uint8_t>(ServerOpcode::kMessageData)).le(subscription_id).le(timestamp_ns).bytes(payload);
  return w.take();
}

std::optional<std::uint64_t> message_data_timestamp(std::span<const std::uint8_t> frame) {
  proto::ByteReader r(frame);
  std::uint8_t op = 0;
  std::uint32_t subscription = 0;
  std::uint64_t timestamp = 0;
  if (!r.le(op) || op != static_cast<std::uint8_t>(ServerOpcode::kMessageData) || !r.le(subscription) || !r.le(timestamp)) {
    return std::nullopt;
  }
  return timestamp;
}

proto::Result<ServerBinary> decode_server_binary(std::span<const std::uint8_t> frame) {
  proto::ByteReader r(frame);
  std::uint8_t op = 0;
  if (!r.le(op)) return proto::make_error(proto::Errc::kTruncated, "an empty binary frame");
  if (op == static_cast<std::uint8_t>(ServerOpcode::kMessageData)) {
    MessageData m;
    if (!r.le(m.subscription_id) || !r.le(m.timestamp_ns)) {
      return proto::make_error(proto::Errc::kTruncated, "Message Data shorter than its 13-byte header");
    }
    const auto rest = r.rest();
    m.payload.assign(rest.begin(), rest.end());
    return ServerBinary{std::move(m)};
  }
  if (op == static_cast<std::uint8_t>(ServerOpcode::kTime)) {
    TimeMessage t;
    if (!r.le(t.timestamp_ns)) return proto::make_error(proto::Errc::kTruncated, "Time shorter than its 9 bytes");
    if (r.remaining() != 0) return proto::make_error(proto::Errc::kBadValue, "Time longer than its 9 bytes");
    return ServerBinary{t};
  }
  return proto::make_error(proto::Errc::kUnknownType, "binary opcode " + std::to_string(op) + " is not one this client reads");
}

}  // namespace pogo::foxglove
