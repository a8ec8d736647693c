#include "pogo/natnet/version.hpp"

#include <string>

namespace pogo::natnet {

proto::Result<Bitstream> bitstream_from(const VersionBytes& v) {
  for (const Bitstream b : kAllBitstreams) {
    const VersionBytes known = version_bytes(b);
    if (v[0] == known[0] && v[1] == known[1]) return b;
  }
  return proto::make_error(proto::Errc::kBadVersion, "natnet: bitstream " + std::to_string(v[0]) + "." +
                                                         std::to_string(v[1]) +
                                                         " is not one of 3.0, 3.1, 4.0, 4.1");
}

VersionBytes version_bytes(Bitstream b) {
  switch (b) {
    case Bitstream::k3_0: return {3, 0, 0, 0};
    case Bitstream::k3_1: return {3, 1, 0, 0};
    case Bitstream::k4_0: return {4, 0, 0, 0};
    case Bitstream::k4_1: return {4, 1, 0, 0};
  }
  return {0, 0, 0, 0};
}

const char* bitstream_name(Bitstream b) {
  switch (b) {
    case Bitstream::k3_0: return "3.0";
    case Bitstream::k3_1: return "3.1";
    case Bitstream::k4_0: return "4.0";
    case Bitstream::k4_1: return "4.1";
  }
  return "?";
}

}  // namespace pogo::natnet
