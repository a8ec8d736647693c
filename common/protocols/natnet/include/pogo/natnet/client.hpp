#pragma once
// A NatNet client over UDP. It never reads a clock: every call that may send a keepalive takes the
// caller's monotonic time in seconds.
//
// Unicast (default): CONNECT, KEEPALIVE and requests go from one command socket, and the server sends
// frames back to that socket, as OptiTrack's own clients do. Multicast: frames arrive on a second
// socket that joins the group on the data port; no keepalives are sent.
//
// Handshake: CONNECT -> SERVERINFO (which fixes the bitstream version) -> REQUEST_MODELDEF -> MODELDEF.
// It runs either blocking (connect) or one datagram at a time (start + receive), so a test can drive
// a client and a server from one thread.

#include <cstdint>
#include <optional>
#include <string>

#include "pogo/natnet/axis.hpp"
#include "pogo/natnet/frame.hpp"
#include "pogo/natnet/model_def.hpp"
#include "pogo/natnet/requests.hpp"
#include "pogo/protocols/sockets.hpp"

namespace pogo::natnet {

enum class Transport { kUnicast, kMulticast };

struct ClientConfig {
  std::string server_address = "127.0.0.1";
  std::uint16_t command_port = kDefaultCommandPort;
  std::string local_address = "0.0.0.0";  ///< the command socket binds here, any port
  Transport transport = Transport::kUnicast;
  std::string multicast_group = kDefaultMulticastGroup;
  std::string multicast_interface = "0.0.0.0";  ///< local address of the interface to join on
  std::uint16_t data_port = kDefaultDataPort;   ///< multicast only
  std::string client_name = "PogoDrone";
  /// Asked for in CONNECT; unset asks for the server's default. SERVERINFO has the last word.
  std::optional<Bitstream> requested_bitstream;
  double keepalive_period_s = 1.0;
  AxisConversion axis = AxisConversion::kYUpToZUp;  ///< applied to every received frame
};

struct ClientEvent {
  enum class Kind { kServerInfo, kModelDef, kFrame, kMessageString, kUnrecognizedRequest, kIgnored };
  Kind kind = Kind::kIgnored;
  FrameOfData frame;  ///< kFrame only, already axis-converted
  std::string text;   ///< kMessageString only
};

class Client {
 public:
  static proto::Result<Client> open(ClientConfig config);

  /// Sends CONNECT; the handshake then advances inside receive().
  proto::Status start(double now_s);
  /// Handles one datagram (waiting up to timeout_ms for it): SERVERINFO makes the client request the
  /// model definitions, MODELDEF completes the handshake, a frame with kFrameModelsChanged requests
  /// them again. Datagrams from other hosts and frames before SERVERINFO are kIgnored.
  proto::Result<ClientEvent> receive(int timeout_ms);
  /// start() then receive() until ready(). Each wait is up to timeout_ms; at most kMaxDatagramsPerCall
  /// datagrams are handled, so a server streaming frames cannot keep the call going forever.
  proto::Status connect(double now_s, int timeout_ms);
  /// Sends a keepalive if due, then returns the next frame (same bounds as connect).
  proto::Result<FrameOfData> poll_frame(double now_s, int timeout_ms);
  /// Unicast only: sends KEEPALIVE when keepalive_period_s has passed since the last CONNECT or KEEPALIVE.
  proto::Status keep_alive(double now_s);
  proto::Status request_model_def();
  proto::Status disconnect();

  bool ready() const { return server_info_.has_value() && model_def_.has_value(); }
  const std::optional<ServerInfo>& server_info() const { return server_info_; }
  const std::optional<ModelDef>& model_def() const { return model_def_; }
  /// Valid once SERVERINFO arrived.
  Bitstream bitstream() const { return bitstream_; }
  std::uint16_t local_port() const { return command_.local_port(); }

  static constexpr int kMaxDatagramsPerCall = 64;

 private:
  Client(ClientConfig config, std::uint32_t server_ip, proto::UdpSocket command,
         std::optional<proto::UdpSocket> data);
  proto::Status send(const proto::Result<Bytes>& message);
  proto::Result<ClientEvent> handle(const proto::Datagram& d);
  proto::Result<ClientEvent> receive_from(const proto::UdpSocket& socket, int timeout_ms);

  ClientConfig config_;
  std::uint32_t server_ip_;
  proto::Endpoint server_command_;
  proto::UdpSocket command_;
  std::optional<proto::UdpSocket> data_;
  std::optional<ServerInfo> server_info_;
  std::optional<ModelDef> model_def_;
  Bitstream bitstream_ = Bitstream::k4_1;
  double last_alive_sent_s_ = 0.0;  ///< last CONNECT or KEEPALIVE
};

}  // namespace pogo::natnet
