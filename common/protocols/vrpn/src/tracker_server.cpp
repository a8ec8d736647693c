#include "pogo/vrpn/tracker_server.hpp"

#include <algorithm>
#include <array>

namespace pogo::vrpn {

using proto::make_error;

namespace {

// What a vrpn_Connection hosting vrpn_Tracker devices registers after its own connection types: the
// vrpn_BaseClass types, then the first vrpn_Tracker types. Pos_Quat therefore gets id 7, not 0,
// which keeps clients honest about learning ids from descriptions.
constexpr std::array<std::string_view, 6> kDeviceTypes = {
    "vrpn_Base text_message", "vrpn_Base ping_message", "vrpn_Base pong_message",
    kPosQuatType,             "vrpn_Tracker Velocity",  "vrpn_Tracker Acceleration"};

constexpr std::size_t kPosQuatIndex = 3;
static_assert(kDeviceTypes[kPosQuatIndex] == kPosQuatType);
constexpr auto kPosQuatTypeId = static_cast<std::int32_t>(kConnectionTypes.size() + kPosQuatIndex);

}  // namespace

Result<TrackerServer> TrackerServer::listen(const ServerConfig& config) {
  if (config.trackers.empty()) return make_error(Errc::kBadValue, "vrpn server: no trackers");
  for (auto it = config.trackers.begin(); it != config.trackers.end(); ++it) {
    if (auto s = validate_name(*it); !s) return s.error();
    if (std::find(config.trackers.begin(), it, *it) != it) {
      return make_error(Errc::kBadValue, "vrpn server: tracker '" + *it + "' listed twice");
    }
  }
  auto listener = proto::TcpListener::listen(config.host, config.port);
  if (!listener) return listener.error();
  return TrackerServer(std::move(listener).value(), config);
}

Status TrackerServer::accept(int timeout_ms, TimeVal now) {
  client_.reset();
  auto stream = listener_.accept(timeout_ms);
  if (!stream) return stream.error();
  auto connection = Connection::handshake(std::move(stream).value(), config_.handshake_timeout_ms);
  if (!connection) return connection.error();
  client_.emplace(std::move(connection).value());
  return send_descriptions(now);
}

Status TrackerServer::send_descriptions(TimeVal now) {
  // Sender ids follow registration order: VRPN's control sender, then one per tracker.
  if (auto s = client_->describe_sender(0, kControlSender, now); !s) return s;
  for (std::size_t i = 0; i < config_.trackers.size(); ++i) {
    if (auto s = client_->describe_sender(static_cast<std::int32_t>(i + 1), config_.trackers[i], now); !s) return s;
  }
  std::int32_t id = 0;
  for (const auto name : kConnectionTypes) {
    if (auto s = client_->describe_type(id++, name, now); !s) return s;
  }
  for (const auto name : kDeviceTypes) {
    if (auto s = client_->describe_type(id++, name, now); !s) return s;
  }
  return proto::ok_status();
}

Status TrackerServer::require_client() const {
  if (!client_) return make_error(Errc::kClosed, "vrpn server: no client");
  return proto::ok_status();
}

Status TrackerServer::send_pose(std::string_view tracker, const PosQuat& report, TimeVal time) {
  const auto it = std::find(config_.trackers.begin(), config_.trackers.end(), tracker);
  if (it == config_.trackers.end()) {
    return make_error(Errc::kBadValue, "vrpn server: unknown tracker '" + std::string(tracker) + "'");
  }
  if (auto s = require_client(); !s) return s;
  const auto body = encode_pos_quat(report);
  if (!body) return body.error();
  const auto sender = static_cast<std::int32_t>(it - config_.trackers.begin()) + 1;
  return client_->send({time, sender, kPosQuatTypeId, *body});
}

Result<std::size_t> TrackerServer::service(int timeout_ms) {
  if (auto s = require_client(); !s) return s.error();
  const auto messages = client_->receive(timeout_ms);
  if (!messages) return messages.error();
  for (const Message& m : *messages) {
    // A client only ever sends us descriptions, but a malformed one means the stream is corrupt.
    if (m.type >= 0) continue;
    const auto decoded = decode_system_message(m.view());
    if (!decoded && decoded.error().code != Errc::kUnknownType) {
      client_->abort(decoded.error());
      return decoded.error();
    }
  }
  return messages->size();
}

}  // namespace pogo::vrpn
