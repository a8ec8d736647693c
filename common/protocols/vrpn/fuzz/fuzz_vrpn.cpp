// libFuzzer entry point for the VRPN codec: every decoder on the raw input, the framer on the input
// cut into chunks, and round trips on whatever decodes. A decoder that throws, reads out of bounds or
// disagrees with its encoder crashes the run.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "pogo/vrpn/framer.hpp"
#include "pogo/vrpn/wire.hpp"

namespace {

using namespace pogo::vrpn;

void check(bool ok) {
  if (!ok) std::abort();
}

void round_trip_message(const Message& m) {
  const auto wire = encode_message(m.view(), 0);
  check(wire.ok());
  const auto back = decode_message(*wire);
  check(back.ok() && *back == m);
}

void round_trip_pos_quat(std::span<const std::uint8_t> body) {
  const auto p = decode_pos_quat(body);
  if (!p) return;
  const auto wire = encode_pos_quat(*p);
  check(wire.ok());
  const auto back = decode_pos_quat(*wire);
  check(back.ok() && *back == *p);
}

void decode_body(const Message& m) {
  if (m.type < 0) {
    (void)decode_system_message(m.view());
  } else {
    round_trip_pos_quat(m.body);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);

  if (const auto c = decode_cookie(in); c) {
    const auto again = encode_cookie(c->log_mode);
    check(again.ok() && decode_cookie(*again).ok());
  }
  (void)decode_header(in);
  if (const auto m = decode_message(in); m) {
    round_trip_message(*m);
    decode_body(*m);
  }
  round_trip_pos_quat(in);

  // The first bytes choose a system type and sender so every system decoder sees the rest as a body.
  if (size >= 5) {
    const auto type = static_cast<std::int32_t>(-1 - (data[0] % 6));
    const auto sender = static_cast<std::int32_t>((std::uint32_t{data[1]} << 24) | (std::uint32_t{data[2]} << 16) |
                                                  (std::uint32_t{data[3]} << 8) | data[4]);
    (void)decode_system_message({{}, sender, type, in.subspan(5)});
  }

  // The framer, with a chunk size picked by the first byte (1 = byte at a time) and a small cap so
  // the oversize path is reachable.
  if (size >= 1) {
    const std::size_t chunk = static_cast<std::size_t>(data[0] % 17) + 1;
    const std::size_t cap = (data[0] & 0x80) != 0 ? 256 : kMaxMessageBytes;
    Framer framer(cap);
    const auto rest = in.subspan(1);
    for (std::size_t at = 0; at < rest.size(); at += chunk) {
      framer.feed(rest.subspan(at, std::min(chunk, rest.size() - at)));
      while (true) {
        auto m = framer.next();
        if (!m || !m->has_value()) break;
        check((*m)->body.size() + kHeaderSize <= cap);
        round_trip_message(**m);
        decode_body(**m);
      }
      check(framer.buffered_bytes() <= rest.size());
    }
  }
  return 0;
}
