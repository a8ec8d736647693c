#pragma once
// Link URIs, as cflib spells them:
//   udp://HOST:PORT                         one UDP datagram per CRTP packet (software in the loop)
//   radio://DEVICE/CHANNEL/RATE[/ADDRESS]   a Crazyradio PA / 2.0, e.g. radio://0/80/2M/E7E7E7E7E7
// with an optional query "?safelink=0" to turn safelink off for firmware that lacks it.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "pogo/protocols/result.hpp"

namespace pogo::link {

enum class DataRate : std::uint8_t { k250K = 0, k1M = 1, k2M = 2 };  // the dongle's request values

struct UdpUri {
  std::string host;
  std::uint16_t port = 0;
};

struct RadioUri {
  int device = 0;                           ///< index among the attached dongles
  int channel = 80;                         ///< 0..125: 2400 + channel MHz
  DataRate rate = DataRate::k2M;
  std::uint64_t address = 0xE7E7E7E7E7ULL;  ///< 40-bit radio address
  bool safelink = true;
};

using Uri = std::variant<UdpUri, RadioUri>;

proto::Result<Uri> parse_uri(std::string_view text);
std::string to_string(const Uri& uri);

}  // namespace pogo::link
