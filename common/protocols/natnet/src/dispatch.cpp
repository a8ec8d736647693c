#include "pogo/natnet/dispatch.hpp"

#include <string>

#include "payload.hpp"

namespace pogo::natnet {
namespace {

template <class Variant, class T>
proto::Result<Variant> lift(proto::Result<T> r) {
  if (!r) return r.error();
  return Variant{std::move(r).value()};
}

proto::Error unknown(std::uint16_t id, const char* side) {
  return proto::make_error(proto::Errc::kUnknownType,
                           "natnet: message " + std::to_string(id) + " is not one a " + side + " receives");
}

}  // namespace

proto::Result<ServerMessage> decode_server_message(std::span<const std::uint8_t> datagram, Bitstream v) {
  const auto m = split_message(datagram);
  if (!m) return m.error();
  switch (static_cast<MessageId>(m->id)) {
    case MessageId::kServerInfo: return lift<ServerMessage>(detail::decode_server_info_payload(m->payload));
    case MessageId::kModelDef: return lift<ServerMessage>(detail::decode_model_def_payload(m->payload, v));
    case MessageId::kFrameOfData: return lift<ServerMessage>(detail::decode_frame_payload(m->payload, v));
    case MessageId::kMessageString: return lift<ServerMessage>(detail::decode_message_string_payload(m->payload));
    case MessageId::kUnrecognizedRequest: return ServerMessage{UnrecognizedRequest{}};
    default: return unknown(m->id, "client");
  }
}

proto::Result<ClientMessage> decode_client_message(std::span<const std::uint8_t> datagram) {
  const auto m = split_message(datagram);
  if (!m) return m.error();
  const auto empty = [&](auto message, const char* what) -> proto::Result<ClientMessage> {
    if (auto s = detail::expect_empty_payload(m->payload, what); !s) return s.error();
    return ClientMessage{message};
  };
  switch (static_cast<MessageId>(m->id)) {
    case MessageId::kConnect: return lift<ClientMessage>(detail::decode_connect_payload(m->payload));
    case MessageId::kRequestModelDef:
      return lift<ClientMessage>(detail::decode_model_def_request_payload(m->payload));
    case MessageId::kRequestFrameOfData: return empty(FrameRequest{}, "REQUEST_FRAMEOFDATA");
    case MessageId::kKeepAlive: return empty(KeepAlive{}, "KEEPALIVE");
    case MessageId::kDisconnect: return empty(Disconnect{}, "DISCONNECT");
    default: return unknown(m->id, "server");
  }
}

}  // namespace pogo::natnet
