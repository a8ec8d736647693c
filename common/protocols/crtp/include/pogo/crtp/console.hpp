#pragma once
// Console (port 0, channel 0): the firmware's printf output, downlink only.

#include <string>

#include "pogo/crtp/message.hpp"

namespace pogo::crtp {

/// Raw bytes of text, at most 30 per packet. The firmware cuts its output at packet boundaries, so a
/// UTF-8 sequence may straddle two packets: join the text before decoding it as UTF-8.
struct ConsoleText {
  static constexpr Route kRoute{Port::kConsole, 0, std::nullopt, "console text"};
  std::string text;
  bool operator==(const ConsoleText&) const = default;
};

}  // namespace pogo::crtp
