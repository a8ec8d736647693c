#pragma once
// The small control messages: what a client sends the server (CONNECT, REQUEST_MODELDEF,
// REQUEST_FRAMEOFDATA, KEEPALIVE, DISCONNECT) and the server's SERVERINFO, MESSAGESTRING and
// UNRECOGNIZED_REQUEST replies. None of their layouts depends on the bitstream version.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "pogo/natnet/message.hpp"
#include "pogo/natnet/version.hpp"

namespace pogo::natnet {

/// SERVERINFO (sSender_Server): char name[256], uint8 app_version[4], uint8 natnet_version[4],
/// uint64 clock frequency, uint16 data port, bool multicast, uint8 group[4]: 279 bytes.
struct ServerInfo {
  std::string app_name;
  VersionBytes app_version{};
  VersionBytes natnet_version{};  ///< the bitstream the server streams to this client
  std::uint64_t high_res_clock_frequency_hz = 0;  ///< ticks per second of the frame timestamps
  std::uint16_t data_port = kDefaultDataPort;
  bool is_multicast = false;
  std::array<std::uint8_t, 4> multicast_group{239, 255, 42, 99};

  /// The layout of the frames that follow; kBadVersion for a version this module does not speak.
  proto::Result<Bitstream> bitstream() const { return bitstream_from(natnet_version); }
  bool operator==(const ServerInfo&) const = default;
};

/// CONNECT: a sender block (char name[256], app and NatNet versions) then the connection options
/// (bool subscribed_data_only, uint8 bitstream[4]) and 4 bytes of padding, 273 bytes as the C++ SDK
/// sends it. An empty payload (older clients and several third-party ones) means all defaults.
struct ConnectRequest {
  std::string client_name;
  VersionBytes client_app_version{};
  VersionBytes client_natnet_version{};
  bool subscribed_data_only = false;
  VersionBytes requested_bitstream{};  ///< all zero: whatever the server streams by default

  bool operator==(const ConnectRequest&) const = default;
};

/// REQUEST_MODELDEF: empty, or an int32 mask of description types (bit n = type n) that Motive 3.1
/// is reported to expect.
struct ModelDefRequest {
  std::optional<std::uint32_t> description_type_mask;
  bool operator==(const ModelDefRequest&) const = default;
};

struct FrameRequest {
  bool operator==(const FrameRequest&) const = default;
};
struct KeepAlive {
  bool operator==(const KeepAlive&) const = default;
};
struct Disconnect {
  bool operator==(const Disconnect&) const = default;
};
struct UnrecognizedRequest {
  bool operator==(const UnrecognizedRequest&) const = default;
};
/// MESSAGESTRING: one NUL-terminated string filling the payload.
struct MessageString {
  std::string text;
  bool operator==(const MessageString&) const = default;
};

inline constexpr std::size_t kServerInfoPayloadBytes = 279;
inline constexpr std::size_t kConnectPayloadBytes = 273;

proto::Result<Bytes> encode(const ServerInfo& m);
proto::Result<Bytes> encode(const ConnectRequest& m);
proto::Result<Bytes> encode(const ModelDefRequest& m);
proto::Result<Bytes> encode(const FrameRequest& m);
proto::Result<Bytes> encode(const KeepAlive& m);
proto::Result<Bytes> encode(const Disconnect& m);
proto::Result<Bytes> encode(const UnrecognizedRequest& m);
proto::Result<Bytes> encode(const MessageString& m);

// Each takes a whole datagram and fails with kUnknownType when it holds another message.
proto::Result<ServerInfo> decode_server_info(std::span<const std::uint8_t> datagram);
proto::Result<ConnectRequest> decode_connect(std::span<const std::uint8_t> datagram);
proto::Result<ModelDefRequest> decode_model_def_request(std::span<const std::uint8_t> datagram);
proto::Result<FrameRequest> decode_frame_request(std::span<const std::uint8_t> datagram);
proto::Result<KeepAlive> decode_keep_alive(std::span<const std::uint8_t> datagram);
proto::Result<Disconnect> decode_disconnect(std::span<const std::uint8_t> datagram);
/// Motive sends it with an empty payload; any payload is accepted and ignored.
proto::Result<UnrecognizedRequest> decode_unrecognized_request(std::span<const std::uint8_t> datagram);
proto::Result<MessageString> decode_message_string(std::span<const std::uint8_t> datagram);

}  // namespace pogo::natnet
