// libFuzzer entry point: the input is one wire packet (header byte, then payload). Both decoders and the
// quaternion decoder must return normally for every input; whatever decodes must encode again and
// decode to a message of the same kind. Crashes, sanitizer reports and the traps below are findings.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <variant>

#include "pogo/crtp/codec.hpp"
#include "pogo/crtp/quaternion.hpp"

namespace {

template <class Message, class Decode, class Encode>
void check_round_trip(const Message& m, Decode decode_fn, Encode encode_fn) {
  const auto again = encode_fn(m);
  if (!again.ok()) {
    // The one value that decodes but may not be sent: RPYT thrust above the firmware's cap.
    if constexpr (std::is_same_v<Message, pogo::crtp::Uplink>) {
      const auto* rpyt = std::get_if<pogo::crtp::RpytSetpoint>(&m);
      if (rpyt != nullptr && rpyt->thrust > pogo::crtp::kRpytMaxThrust) return;
    }
    __builtin_trap();
  }
  const auto twice = decode_fn(*again);
  if (!twice.ok() || twice->index() != m.index()) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);

  if (size >= 4) {
    std::uint32_t word = 0;
    std::memcpy(&word, data, sizeof word);
    const auto q = pogo::crtp::decompress_quaternion(word);
    if (q.ok() && !pogo::crtp::compress_quaternion(*q).ok()) __builtin_trap();
  }

  const auto packet = pogo::crtp::parse(bytes);
  if (!packet.ok()) return 0;

  if (const auto up = pogo::crtp::decode_uplink(*packet); up.ok()) {
    check_round_trip(*up, pogo::crtp::decode_uplink, pogo::crtp::encode_uplink);
  }
  if (const auto down = pogo::crtp::decode_downlink(*packet); down.ok()) {
    check_round_trip(*down, pogo::crtp::decode_downlink, pogo::crtp::encode_downlink);
  }
  return 0;
}
