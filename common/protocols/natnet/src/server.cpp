#include "pogo/natnet/server.hpp"

#include <algorithm>
#include <utility>

#include "overloaded.hpp"
#include "pogo/natnet/dispatch.hpp"

namespace pogo::natnet {
namespace {

constexpr VersionBytes kNoVersion{0, 0, 0, 0};

/// The bitstream a CONNECT asks for, if it asks for one this module speaks.
std::optional<Bitstream> asked_bitstream(const ConnectRequest& c) {
  if (c.requested_bitstream == kNoVersion) return std::nullopt;
  const auto b = bitstream_from(c.requested_bitstream);
  return b ? std::optional<Bitstream>(*b) : std::nullopt;
}

bool wants_rigid_bodies(const ModelDefRequest& r) {
  constexpr std::uint32_t bit = 1u << static_cast<int>(DescriptionType::kRigidBody);
  return !r.description_type_mask || (*r.description_type_mask & bit) != 0;
}

}  // namespace

Server::Server(ServerConfig config, proto::UdpSocket command, proto::UdpSocket data,
               std::array<std::uint8_t, 4> group)
    : config_(std::move(config)), command_(std::move(command)), data_(std::move(data)), group_(group) {}

proto::Result<Server> Server::open(ServerConfig config) {
  const auto group = proto::parse_ipv4(config.multicast_group);
  if (!group) return group.error();
  const std::array<std::uint8_t, 4> group_bytes{
      static_cast<std::uint8_t>(*group >> 24), static_cast<std::uint8_t>(*group >> 16),
      static_cast<std::uint8_t>(*group >> 8), static_cast<std::uint8_t>(*group)};
  auto command = proto::UdpSocket::bind(config.bind_address, config.command_port);
  if (!command) return command.error();
  auto data = proto::UdpSocket::bind(config.bind_address, config.data_port);
  if (!data) return data.error();
  return Server(std::move(config), std::move(command).value(), std::move(data).value(), group_bytes);
}

proto::Result<std::size_t> Server::poll(double now_s, int timeout_ms) {
  forget_silent(now_s);
  std::size_t handled = 0;
  int wait_ms = timeout_ms;
  while (handled < kMaxDatagramsPerPoll) {
    auto d = command_.receive(wait_ms);
    if (!d) {
      if (d.error().code == proto::Errc::kTimeout) break;
      return d.error();
    }
    if (auto s = handle(*d, now_s); !s) return s.error();
    ++handled;
    wait_ms = 0;  // then only what is already queued
  }
  return handled;
}

proto::Status Server::handle(const proto::Datagram& d, double now_s) {
  ++stats_.datagrams;
  auto message = decode_client_message(d.bytes);
  if (!message) {
    if (message.error().code != proto::Errc::kUnknownType) {
      ++stats_.malformed;
      return proto::ok_status();
    }
    ++stats_.unrecognized;
    // Never answer an answer: two servers would otherwise bounce UNRECOGNIZED_REQUEST forever.
    const auto id = split_message(d.bytes)->id;
    if (id == static_cast<std::uint16_t>(MessageId::kUnrecognizedRequest)) return proto::ok_status();
    return reply(encode(UnrecognizedRequest{}), d.from);
  }
  const bool unicast = !config_.multicast;
  return std::visit(
      detail::Overloaded{
          [&](const ConnectRequest& c) -> proto::Status {
            ServerInfo info;
            info.app_name = config_.app_name;
            info.app_version = config_.app_version;
            info.high_res_clock_frequency_hz = config_.high_res_clock_frequency_hz;
            info.data_port = data_.local_port();
            info.is_multicast = config_.multicast;
            info.multicast_group = group_;
            info.natnet_version = version_bytes(
                unicast ? remember(d.from, now_s, asked_bitstream(c)).bitstream : config_.bitstream);
            return reply(encode(info), d.from);
          },
          [&](const ModelDefRequest& r) -> proto::Status {
            ModelDef model;
            if (wants_rigid_bodies(r)) model.rigid_bodies = model_.rigid_bodies;
            return reply(encode(model, bitstream_for(d.from)), d.from);
          },
          [&](const FrameRequest&) -> proto::Status {
            if (!last_frame_) return proto::ok_status();
            return reply(encode(*last_frame_, bitstream_for(d.from)), d.from);
          },
          [&](const KeepAlive&) -> proto::Status {
            if (unicast) remember(d.from, now_s, std::nullopt);
            return proto::ok_status();
          },
          [&](const Disconnect&) -> proto::Status {
            std::erase_if(clients_, [&](const ServerClient& c) { return c.endpoint == d.from; });
            return proto::ok_status();
          },
      },
      *message);
}

ServerClient& Server::remember(const proto::Endpoint& from, double now_s, std::optional<Bitstream> asked) {
  for (ServerClient& c : clients_) {
    if (c.endpoint == from) {
      c.last_heard_s = now_s;
      if (asked) c.bitstream = *asked;
      return c;
    }
  }
  clients_.push_back(ServerClient{from, asked.value_or(config_.bitstream), now_s});
  return clients_.back();
}

Bitstream Server::bitstream_for(const proto::Endpoint& from) const {
  for (const ServerClient& c : clients_) {
    if (c.endpoint == from) return c.bitstream;
  }
  return config_.bitstream;
}

proto::Status Server::reply(const proto::Result<Bytes>& message, const proto::Endpoint& to) {
  if (!message) return message.error();
  return command_.send_to(*message, to);
}

void Server::forget_silent(double now_s) {
  std::erase_if(clients_,
                [&](const ServerClient& c) { return now_s - c.last_heard_s > config_.client_timeout_s; });
}

proto::Status Server::publish(const FrameOfData& frame, double now_s) {
  forget_silent(now_s);
  last_frame_ = frame;
  std::optional<proto::Error> first_error;
  const auto send = [&](const Bytes& bytes, const proto::Endpoint& to) {
    if (auto s = data_.send_to(bytes, to); !s) {
      if (!first_error) first_error = s.error();
    } else {
      ++stats_.frames_sent;
    }
  };
  if (config_.multicast) {
    const auto bytes = encode(frame, config_.bitstream);
    if (!bytes) return bytes.error();
    send(*bytes, proto::Endpoint{config_.multicast_group, data_.local_port()});
  } else {
    // One encoding per bitstream in use, not one per client.
    for (const Bitstream v : kAllBitstreams) {
      const bool used = std::any_of(clients_.begin(), clients_.end(),
                                    [&](const ServerClient& c) { return c.bitstream == v; });
      if (!used) continue;
      const auto bytes = encode(frame, v);
      if (!bytes) return bytes.error();
      for (const ServerClient& c : clients_) {
        if (c.bitstream == v) send(*bytes, c.endpoint);
      }
    }
  }
  if (first_error) return *first_error;
  return proto::ok_status();
}

}  // namespace pogo::natnet
