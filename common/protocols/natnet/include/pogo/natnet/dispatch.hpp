#pragma once
// Decoding a datagram whose message id is not known in advance: what a client receives from the
// server, and what the server receives from clients.

#include <span>
#include <variant>

#include "pogo/natnet/frame.hpp"
#include "pogo/natnet/model_def.hpp"
#include "pogo/natnet/requests.hpp"

namespace pogo::natnet {

using ServerMessage = std::variant<ServerInfo, ModelDef, FrameOfData, MessageString, UnrecognizedRequest>;
using ClientMessage = std::variant<ConnectRequest, ModelDefRequest, FrameRequest, KeepAlive, Disconnect>;

/// kUnknownType for any other message id.
proto::Result<ServerMessage> decode_server_message(std::span<const std::uint8_t> datagram, Bitstream v);
proto::Result<ClientMessage> decode_client_message(std::span<const std::uint8_t> datagram);

}  // namespace pogo::natnet
