#pragma once
// A NatNet server over UDP, as the plant emulator's stand-in for Motive. It never reads a clock: the
// caller passes its monotonic time in seconds.
//
// It answers CONNECT with SERVERINFO and REQUEST_MODELDEF with MODELDEF, and records a unicast client
// under the address and port its CONNECT or KEEPALIVE came from; a client silent for longer than
// client_timeout_s is forgotten, DISCONNECT forgets it at once. Frames go out from a separate data
// socket (the libNatNet client routes frames by the server's data port) to every unicast client, or
// to the multicast group on the data port. A unicast client that asks in CONNECT for a bitstream this
// module speaks gets that one; SERVERINFO tells each client what it will receive. KEEPALIVE has no
// reply; messages of other ids get UNRECOGNIZED_REQUEST; malformed datagrams are counted and dropped.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pogo/natnet/frame.hpp"
#include "pogo/natnet/model_def.hpp"
#include "pogo/natnet/requests.hpp"
#include "pogo/protocols/sockets.hpp"

namespace pogo::natnet {

struct ServerConfig {
  std::string bind_address = "0.0.0.0";
  std::uint16_t command_port = kDefaultCommandPort;  ///< 0: any free port
  std::uint16_t data_port = kDefaultDataPort;        ///< source port of frames; 0: any free port
  Bitstream bitstream = Bitstream::k4_1;             ///< for multicast and clients that ask for none
  std::string app_name = "Motive";
  VersionBytes app_version{3, 1, 0, 0};
  std::uint64_t high_res_clock_frequency_hz = 1'000'000'000;
  double client_timeout_s = 5.0;
  bool multicast = false;
  std::string multicast_group = kDefaultMulticastGroup;
};

struct ServerClient {
  proto::Endpoint endpoint;
  Bitstream bitstream = Bitstream::k4_1;
  double last_heard_s = 0.0;
};

struct ServerStats {
  std::size_t datagrams = 0;
  std::size_t malformed = 0;     ///< bad header or payload, dropped
  std::size_t unrecognized = 0;  ///< answered with UNRECOGNIZED_REQUEST
  std::size_t frames_sent = 0;
};

class Server {
 public:
  static proto::Result<Server> open(ServerConfig config);

  void set_model_def(ModelDef model) { model_ = std::move(model); }
  /// Waits up to timeout_ms for a request, then handles it and whatever else is queued (at most
  /// kMaxDatagramsPerPoll). Returns how many datagrams it handled; only socket failures are errors.
  proto::Result<std::size_t> poll(double now_s, int timeout_ms);
  /// Forgets silent clients, then sends the frame to every client (or the group). The frame is kept
  /// to answer REQUEST_FRAMEOFDATA.
  proto::Status publish(const FrameOfData& frame, double now_s);

  const std::vector<ServerClient>& clients() const { return clients_; }
  const ServerStats& stats() const { return stats_; }
  std::uint16_t command_port() const { return command_.local_port(); }
  std::uint16_t data_port() const { return data_.local_port(); }

  static constexpr std::size_t kMaxDatagramsPerPoll = 256;

 private:
  Server(ServerConfig config, proto::UdpSocket command, proto::UdpSocket data,
         std::array<std::uint8_t, 4> group);
  proto::Status handle(const proto::Datagram& d, double now_s);
  ServerClient& remember(const proto::Endpoint& from, double now_s, std::optional<Bitstream> asked);
  Bitstream bitstream_for(const proto::Endpoint& from) const;
  proto::Status reply(const proto::Result<Bytes>& message, const proto::Endpoint& to);
  void forget_silent(double now_s);

  ServerConfig config_;
  proto::UdpSocket command_;
  proto::UdpSocket data_;
  std::array<std::uint8_t, 4> group_;
  ModelDef model_;
  std::optional<FrameOfData> last_frame_;
  std::vector<ServerClient> clients_;
  ServerStats stats_;
};

}  // namespace pogo::natnet
