#pragma once
// A minimal VRPN tracker server: one client at a time over TCP, speaking what a vrpn_Tracker server
// sends a tracker client (cookie, sender and type descriptions, Pos_Quat reports). For tests and the
// plant emulator; it does not answer the UDP connection requests of VRPN's default clients, so clients
// must connect over TCP ("tcp://" in VRPN terms), as TrackerClient does.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pogo/protocols/sockets.hpp"
#include "pogo/vrpn/connection.hpp"
#include "pogo/vrpn/wire.hpp"

namespace pogo::vrpn {

struct ServerConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultPort;  ///< 0 picks a free port
  std::vector<std::string> trackers;  ///< sender names, e.g. "cf1", "cf2"
  int handshake_timeout_ms = 2000;
};

class TrackerServer {
 public:
  /// kBadValue for no trackers, a duplicate or an invalid name.
  static Result<TrackerServer> listen(const ServerConfig& config);

  std::uint16_t port() const { return listener_.local_port(); }

  /// Waits up to timeout_ms for a client (replacing any current one), exchanges cookies and sends
  /// the descriptions stamped now, so the client can map ids to names before the first report.
  Status accept(int timeout_ms, TimeVal now);
  bool connected() const { return client_.has_value() && !client_->failed(); }

  /// One report of tracker (a name from the config), stamped with the measurement time.
  Status send_pose(std::string_view tracker, const PosQuat& report, TimeVal time);

  /// Reads and checks what the client sent (its own descriptions), so a vanished client shows as
  /// kClosed. Returns the number of messages read.
  Result<std::size_t> service(int timeout_ms);

  void disconnect() { client_.reset(); }

 private:
  TrackerServer(proto::TcpListener l, ServerConfig c) : listener_(std::move(l)), config_(std::move(c)) {}
  Status send_descriptions(TimeVal now);
  Status require_client() const;

  proto::TcpListener listener_;
  ServerConfig config_;
  std::optional<Connection> client_;
};

}  // namespace pogo::vrpn
