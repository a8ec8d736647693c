#pragma once
// Payload-level decoders behind the public datagram-level ones, shared with the dispatchers so a
// datagram's header is checked once.

#include <span>

#include "pogo/natnet/frame.hpp"
#include "pogo/natnet/model_def.hpp"
#include "pogo/natnet/requests.hpp"

namespace pogo::natnet::detail {

/// The payload of a datagram that must hold message `expected` (kUnknownType otherwise).
proto::Result<std::span<const std::uint8_t>> payload_of(std::span<const std::uint8_t> datagram,
                                                        MessageId expected);

proto::Result<ServerInfo> decode_server_info_payload(std::span<const std::uint8_t> payload);
proto::Result<ConnectRequest> decode_connect_payload(std::span<const std::uint8_t> payload);
proto::Result<ModelDefRequest> decode_model_def_request_payload(std::span<const std::uint8_t> payload);
proto::Result<MessageString> decode_message_string_payload(std::span<const std::uint8_t> payload);
/// FRAMEOFDATA, KEEPALIVE and DISCONNECT requests carry nothing.
proto::Status expect_empty_payload(std::span<const std::uint8_t> payload, const char* what);
proto::Result<ModelDef> decode_model_def_payload(std::span<const std::uint8_t> payload, Bitstream v);
proto::Result<FrameOfData> decode_frame_payload(std::span<const std::uint8_t> payload, Bitstream v);

}  // namespace pogo::natnet::detail
