#pragma once
// The Foxglove WebSocket protocol's server-to-client messages (subprotocol foxglove.websocket.v1, which Foxglove and
// Lichtblick speak; foxglove.sdk.v1 is the same protocol under the SDK's name): JSON text frames keyed by "op", and
// binary frames of a one-byte opcode with little-endian integers after it. The encoders are what the bridge sends;
// the decoders are for clients (tests, benchmarks) and are total.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::foxglove {

/// The subprotocols a server may choose from the client's offer, in order of preference.
inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";
inline constexpr std::string_view kSdkSubprotocol = "foxglove.sdk.v1";

/// A status message's level, as the protocol numbers them.
enum class StatusLevel : std::uint8_t { kInfo = 0, kWarning = 1, kError = 2 };

struct ServerInfo {
  std::string name;
  std::vector<std::string> capabilities;         ///< sent as an array even when empty (clients index it)
  std::vector<std::string> supported_encodings;  ///< only sent when not empty (client publishing)
  std::vector<std::pair<std::string, std::string>> metadata;
  std::string session_id;  ///< stable for a server process: a client that reconnects keeps its state
  bool operator==(const ServerInfo&) const = default;
};

/// One channel the server offers: a topic with its message encoding and schema.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         ///< e.g. "cdr"
  std::string schema_name;      ///< for omgidl the scoped name, e.g. "pogo::msg::VehicleState"
  std::string schema;           ///< for omgidl the IDL text itself (not base64), self-contained
  std::string schema_encoding;  ///< e.g. "omgidl"; without it a client takes cdr for ros2msg
  bool operator==(const Channel&) const = default;
};

std::string encode_server_info(const ServerInfo& info);
std::string encode_advertise(std::span<const Channel> channels);
std::string encode_unadvertise(std::span<const std::uint32_t> channel_ids);
/// id: empty for none; a later status with the same id replaces the earlier one in the client.
std::string encode_status(StatusLevel level, std::string_view message, std::string_view id = {});
std::string encode_remove_status(std::span<const std::string> status_ids);

/// Binary opcodes from server to client.
enum class ServerOpcode : std::uint8_t { kMessageData = 0x01, kTime = 0x02 };

/// Message Data: opcode, the client's subscription id (u32), the message's timestamp (u64 ns), the payload.
std::vector<std::uint8_t> encode_message_data(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                              std::span<const std::uint8_t> payload);
inline constexpr std::size_t kMessageDataHeaderBytes = 13;

struct MessageData {
  std::uint32_t subscription_id = 0;
  std::uint64_t timestamp_ns = 0;
  std::vector<std::uint8_t> payload;
  bool operator==(const MessageData&) const = default;
};
struct TimeMessage {
  std::uint64_t timestamp_ns = 0;
  bool operator==(const TimeMessage&) const = default;
};
using ServerBinary = std::variant<MessageData, TimeMessage>;
/// A binary frame from a server; an opcode this side does not read is kUnknownType.
proto::Result<ServerBinary> decode_server_binary(std::span<const std::uint8_t> frame);
/// A Message Data frame's timestamp without copying its payload (the server's own accounting of what it sent);
/// nullopt for any other frame.
std::optional<std::uint64_t> message_data_timestamp(std::span<const std::uint8_t> frame);

}  // namespace pogo::foxglove
