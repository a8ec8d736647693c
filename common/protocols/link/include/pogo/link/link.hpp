#pragma once
// One interface for every way of reaching a Crazyflie (or its emulation) with CRTP packets.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "pogo/crtp/packet.hpp"
#include "pogo/protocols/result.hpp"

namespace pogo::link {

struct LinkStats {
  std::uint64_t sent = 0;      ///< packets handed to the link (null polls included for the radio)
  std::uint64_t acked = 0;     ///< acknowledged by the vehicle (the radio knows; UDP cannot)
  std::uint64_t retries = 0;   ///< retransmissions, hardware and software
  std::uint64_t lost = 0;      ///< transmissions that were not acknowledged (radio)
  std::uint64_t received = 0;  ///< downlink packets delivered
  bool link_lost = false;      ///< too many packets in a row went unacknowledged
};

class Link {
 public:
  virtual ~Link() = default;
  /// Sends one packet. Errors: kLinkLost once the link is declared lost, kIo, kOversized.
  virtual proto::Status send(const crtp::Packet& packet) = 0;
  /// The next downlink packet, waiting up to timeout_ms; nullopt when none came.
  virtual proto::Result<std::optional<crtp::Packet>> receive(int timeout_ms) = 0;
  /// Lets a link that only hears the vehicle in acknowledgements poll for downlink data when due.
  /// now_s is the caller's monotonic time; links that need no polling ignore it.
  virtual proto::Status idle(double now_s) = 0;
  virtual LinkStats stats() const = 0;
  virtual std::string uri() const = 0;
};

/// Opens the link a URI names (see uri.hpp) on a dongle of its own (link_opener.hpp shares dongles among links).
proto::Result<std::unique_ptr<Link>> open_link(std::string_view uri);

}  // namespace pogo::link
