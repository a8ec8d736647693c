#include "pogo/natnet/client.hpp"

#include <utility>

#include "overloaded.hpp"
#include "pogo/natnet/dispatch.hpp"

namespace pogo::natnet {
namespace {

using Kind = ClientEvent::Kind;

ClientEvent event(Kind kind) {
  ClientEvent e;
  e.kind = kind;
  return e;
}

/// Asking for rigid-body descriptions only: Motive 3.1 is reported to drop an empty REQUEST_MODELDEF.
constexpr std::uint32_t kRigidBodyDescriptionsMask = 1u << static_cast<int>(DescriptionType::kRigidBody);

}  // namespace

Client::Client(ClientConfig config, std::uint32_t server_ip, proto::UdpSocket command,
               std::optional<proto::UdpSocket> data)
    : config_(std::move(config)),
      server_ip_(server_ip),
      server_command_{config_.server_address, config_.command_port},
      command_(std::move(command)),
      data_(std::move(data)) {}

proto::Result<Client> Client::open(ClientConfig config) {
  const auto server_ip = proto::parse_ipv4(config.server_address);
  if (!server_ip) return server_ip.error();
  auto command = proto::UdpSocket::bind(config.local_address, 0);
  if (!command) return command.error();
  std::optional<proto::UdpSocket> data;
  if (config.transport == Transport::kMulticast) {
    auto socket = proto::UdpSocket::bind_shared("0.0.0.0", config.data_port);
    if (!socket) return socket.error();
    if (auto s = socket->join_multicast(config.multicast_group, config.multicast_interface); !s) return s.error();
    data = std::move(socket).value();
  }
  return Client(std::move(config), *server_ip, std::move(command).value(), std::move(data));
}

proto::Status Client::send(const proto::Result<Bytes>& message) {
  if (!message) return message.error();
  return command_.send_to(*message, server_command_);
}

proto::Status Client::start(double now_s) {
  server_info_.reset();
  model_def_.reset();
  ConnectRequest connect;
  connect.client_name = config_.client_name;
  if (config_.requested_bitstream) connect.requested_bitstream = version_bytes(*config_.requested_bitstream);
  if (auto s = send(encode(connect)); !s) return s;
  last_alive_sent_s_ = now_s;
  return proto::ok_status();
}

proto::Status Client::keep_alive(double now_s) {
  if (config_.transport != Transport::kUnicast || now_s - last_alive_sent_s_ < config_.keepalive_period_s) {
    return proto::ok_status();
  }
  if (auto s = send(encode(KeepAlive{})); !s) return s;
  last_alive_sent_s_ = now_s;
  return proto::ok_status();
}

proto::Status Client::request_model_def() {
  return send(encode(ModelDefRequest{kRigidBodyDescriptionsMask}));
}

proto::Status Client::disconnect() {
  server_info_.reset();
  model_def_.reset();
  return send(encode(Disconnect{}));
}

proto::Result<ClientEvent> Client::receive(int timeout_ms) {
  // Multicast frames come on the data socket; replies to requests still come on the command socket.
  if (data_ && server_info_) {
    auto reply = command_.receive(0);
    if (reply) return handle(*reply);
    if (reply.error().code != proto::Errc::kTimeout) return reply.error();
    return receive_from(*data_, timeout_ms);
  }
  return receive_from(command_, timeout_ms);
}

proto::Result<ClientEvent> Client::receive_from(const proto::UdpSocket& socket, int timeout_ms) {
  auto d = socket.receive(timeout_ms);
  if (!d) return d.error();
  return handle(*d);
}

proto::Result<ClientEvent> Client::handle(const proto::Datagram& d) {
  const auto from = proto::parse_ipv4(d.from.host);
  if (!from || *from != server_ip_) return event(Kind::kIgnored);
  const auto view = split_message(d.bytes);
  if (!view) return view.error();
  const auto id = static_cast<MessageId>(view->id);
  // Frames and descriptions cannot be read before SERVERINFO names their layout.
  if (!server_info_ && (id == MessageId::kFrameOfData || id == MessageId::kModelDef)) return event(Kind::kIgnored);

  auto message = decode_server_message(d.bytes, bitstream_);
  if (!message) {
    if (message.error().code == proto::Errc::kUnknownType) return event(Kind::kIgnored);
    return message.error();
  }
  return std::visit(
      detail::Overloaded{
          [&](ServerInfo& info) -> proto::Result<ClientEvent> {
            const auto b = info.bitstream();
            if (!b) return b.error();
            if (info.is_multicast != (config_.transport == Transport::kMulticast)) {
              return proto::make_error(proto::Errc::kBadValue,
                                       std::string("natnet: server streams ") +
                                           (info.is_multicast ? "multicast" : "unicast") +
                                           ", the client is configured the other way");
            }
            bitstream_ = *b;
            server_info_ = std::move(info);
            if (auto s = request_model_def(); !s) return s.error();
            return event(Kind::kServerInfo);
          },
          [&](ModelDef& model) -> proto::Result<ClientEvent> {
            model_def_ = std::move(model);
            return event(Kind::kModelDef);
          },
          [&](FrameOfData& frame) -> proto::Result<ClientEvent> {
            if ((frame.params & kFrameModelsChanged) != 0) {
              if (auto s = request_model_def(); !s) return s.error();
            }
            convert(frame, config_.axis);
            ClientEvent e = event(Kind::kFrame);
            e.frame = std::move(frame);
            return e;
          },
          [&](MessageString& text) -> proto::Result<ClientEvent> {
            ClientEvent e = event(Kind::kMessageString);
            e.text = std::move(text.text);
            return e;
          },
          [&](UnrecognizedRequest&) -> proto::Result<ClientEvent> { return event(Kind::kUnrecognizedRequest); },
      },
      *message);
}

proto::Status Client::connect(double now_s, int timeout_ms) {
  if (auto s = start(now_s); !s) return s;
  for (int i = 0; i < kMaxDatagramsPerCall; ++i) {
    const auto e = receive(timeout_ms);
    if (!e) return e.error();
    if (ready()) return proto::ok_status();
  }
  return proto::make_error(proto::Errc::kTimeout, "natnet: no handshake after " +
                                                      std::to_string(kMaxDatagramsPerCall) + " datagrams");
}

proto::Result<FrameOfData> Client::poll_frame(double now_s, int timeout_ms) {
  if (auto s = keep_alive(now_s); !s) return s.error();
  for (int i = 0; i < kMaxDatagramsPerCall; ++i) {
    auto e = receive(timeout_ms);
    if (!e) return e.error();
    if (e->kind == Kind::kFrame) return std::move(e->frame);
  }
  return proto::make_error(proto::Errc::kTimeout,
                           "natnet: no frame among " + std::to_string(kMaxDatagramsPerCall) + " datagrams");
}

}  // namespace pogo::natnet
