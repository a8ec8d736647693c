#include "pogo/link/shared_radio.hpp"

#include <algorithm>
#include <array>

namespace pogo::link {
namespace {

using proto::Errc;
using proto::make_error;

// cflib's values: 0 dBm, ARC 3 hardware retransmissions, ARD sized for a 32-byte ACK payload.
constexpr std::uint16_t kPower0dBm = 3;
constexpr std::uint16_t kRetryCount = 3;
constexpr std::uint16_t kRetryDelayForAckBytes = 0x80 | 32;

std::array<std::uint8_t, 5> address_bytes(std::uint64_t address) {
  std::array<std::uint8_t, 5> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::uint8_t>(address >> (8 * (4 - i)));
  return out;
}

}  // namespace

proto::Result<std::shared_ptr<SharedRadio>> SharedRadio::open(std::unique_ptr<UsbTransport> usb, int usb_timeout_ms) {
  if (!usb) return make_error(Errc::kIo, "no USB transport");
  std::shared_ptr<SharedRadio> radio(new SharedRadio(std::move(usb), usb_timeout_ms));
  for (const auto& [request, value] : {std::pair{RadioRequest::kSetPower, kPower0dBm}, std::pair{RadioRequest::kSetRetryCount, kRetryCount},
                                       std::pair{RadioRequest::kSetRetryDelay, kRetryDelayForAckBytes}}) {
    if (auto s = radio->set(request, value); !s) return s.error();
  }
  return radio;
}

proto::Status SharedRadio::set(RadioRequest request, std::uint16_t value, std::span<const std::uint8_t> data) {
  ++counters_.setting_changes;
  return usb_->control_out(request, value, data);
}

proto::Status SharedRadio::tune(const RadioUri& to, bool ack) {
  // A failed request leaves the dongle's state unknown: forget it, so the next use sets it again.
  if (rate_ != to.rate) {
    rate_.reset();
    if (auto s = set(RadioRequest::kSetDataRate, static_cast<std::uint16_t>(to.rate)); !s) return s;
    rate_ = to.rate;
  }
  if (channel_ != to.channel) {
    channel_.reset();
    if (auto s = set(RadioRequest::kSetChannel, static_cast<std::uint16_t>(to.channel)); !s) return s;
    channel_ = to.channel;
  }
  if (ack_ != ack) {
    ack_.reset();
    if (auto s = set(RadioRequest::kAckEnable, ack ? 1 : 0); !s) return s;
    ack_ = ack;
  }
  const std::uint64_t address = ack ? to.address : kBroadcastAddress;
  if (address_ != address) {
    address_.reset();
    const auto bytes = address_bytes(address);
    if (auto s = set(RadioRequest::kSetAddress, 0, bytes); !s) return s;
    address_ = address;
  }
  return proto::ok_status();
}

proto::Result<RadioAck> SharedRadio::exchange(const RadioUri& to, std::span<const std::uint8_t> bytes) {
  if (auto s = tune(to); !s) return s.error();
  ++counters_.exchanges;
  if (auto s = usb_->bulk_out(bytes, usb_timeout_ms_); !s) return s.error();
  std::array<std::uint8_t, 64> buf{};
  const auto n = usb_->bulk_in(buf, usb_timeout_ms_);
  if (!n) return n.error();
  if (*n == 0) return make_error(Errc::kIo, "empty answer from the Crazyradio");
  RadioAck a;
  a.acked = (buf[0] & 0x01) != 0;
  a.retries = buf[0] >> 4;
  a.downlink.assign(buf.begin() + 1, buf.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(*n, buf.size())));
  return a;
}

proto::Status SharedRadio::broadcast(const RadioUri& on, std::span<const std::uint8_t> bytes) {
  if (auto s = tune(on, false); !s) return s;
  ++counters_.broadcasts;
  return usb_->bulk_out(bytes, usb_timeout_ms_);
}

}  // namespace pogo::link
