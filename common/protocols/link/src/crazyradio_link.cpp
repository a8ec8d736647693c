#include "pogo/link/crazyradio_link.hpp"

#include <array>

namespace pogo::link {
namespace {

using proto::Errc;
using proto::make_error;

// cflib's values: 0 dBm, ARC 3 hardware retransmissions, ARD sized for a 32-byte ACK payload.
constexpr std::uint16_t kPower0dBm = 3;
constexpr std::uint16_t kRetryCount = 3;
constexpr std::uint16_t kRetryDelayForAckBytes = 0x80 | 32;
const std::array<std::uint8_t, 3> kSafelinkRequest{0xFF, 0x05, 0x01};

}  // namespace

proto::Result<std::unique_ptr<CrazyradioLink>> CrazyradioLink::open(std::unique_ptr<UsbTransport> usb, const RadioUri& uri,
                                                                     const RadioTiming& timing) {
  if (!usb) return make_error(Errc::kIo, "no USB transport");
  std::unique_ptr<CrazyradioLink> link(new CrazyradioLink(std::move(usb), uri, timing));
  if (auto s = link->configure(); !s) return s.error();
  if (uri.safelink) link->negotiate_safelink();
  return link;
}

proto::Status CrazyradioLink::configure() {
  std::array<std::uint8_t, 5> address{};
  for (int i = 0; i < 5; ++i) address[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(uri_.address >> (8 * (4 - i)));
  const auto none = std::span<const std::uint8_t>{};
  const std::pair<RadioRequest, std::uint16_t> settings[] = {
      {RadioRequest::kSetDataRate, static_cast<std::uint16_t>(uri_.rate)},
      {RadioRequest::kSetChannel, static_cast<std::uint16_t>(uri_.channel)},
      {RadioRequest::kSetPower, kPower0dBm},
      {RadioRequest::kSetRetryCount, kRetryCount},
      {RadioRequest::kSetRetryDelay, kRetryDelayForAckBytes},
      {RadioRequest::kAckEnable, 1},
  };
  for (const auto& [request, value] : settings) {
    if (auto s = usb_->control_out(request, value, none); !s) return s;
  }
  return usb_->control_out(RadioRequest::kSetAddress, 0, address);
}

proto::Result<CrazyradioLink::Ack> CrazyradioLink::exchange(std::span<const std::uint8_t> bytes) {
  if (auto s = usb_->bulk_out(bytes, timing_.usb_timeout_ms); !s) return s.error();
  std::array<std::uint8_t, 64> buf{};
  const auto n = usb_->bulk_in(buf, timing_.usb_timeout_ms);
  if (!n) return n.error();
  if (*n == 0) return make_error(Errc::kIo, "empty answer from the Crazyradio");
  Ack a;
  a.acked = (buf[0] & 0x01) != 0;
  a.retries = buf[0] >> 4;
  a.downlink.assign(buf.begin() + 1, buf.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(*n, buf.size())));
  return a;
}

void CrazyradioLink::negotiate_safelink() {
  for (int i = 0; i < timing_.safelink_attempts && !safelink_; ++i) {
    const auto a = exchange(kSafelinkRequest);
    if (a && a->acked && a->downlink.size() == kSafelinkRequest.size() &&
        std::equal(kSafelinkRequest.begin(), kSafelinkRequest.end(), a->downlink.begin())) {
      safelink_ = true;
    }
  }
}

proto::Status CrazyradioLink::transmit(std::vector<std::uint8_t> bytes) {
  if (stats_.link_lost) return make_error(Errc::kLinkLost, "the radio link is lost");
  ++stats_.sent;
  while (true) {
    if (safelink_) bytes[0] = static_cast<std::uint8_t>((bytes[0] & 0xF3) | (up_toggle_ << 3) | (down_toggle_ << 2));
    const auto a = exchange(bytes);
    if (!a) return a.error();
    stats_.retries += static_cast<std::uint64_t>(a->retries);
    if (a->acked) {
      ++stats_.acked;
      unacked_in_row_ = 0;
      if (safelink_) up_toggle_ ^= 1;
      bool fresh = !a->downlink.empty();
      if (fresh && safelink_) {
        fresh = ((a->downlink[0] >> 2) & 1) == down_toggle_;
        if (fresh) down_toggle_ ^= 1;
      }
      if (fresh) {
        auto p = crtp::parse(a->downlink);
        if (p && !crtp::is_null(*p)) {
          inbox_.push_back(std::move(*p));
          ++stats_.received;
        }
      }
      empty_acks_in_row_ = fresh ? 0 : empty_acks_in_row_ + 1;
      return proto::ok_status();
    }
    ++stats_.lost;
    if (++unacked_in_row_ >= timing_.lost_after_unacked) {
      stats_.link_lost = true;
      return make_error(Errc::kLinkLost, "the radio link is lost: " + std::to_string(unacked_in_row_) +
                                             " packets in a row were not acknowledged");
    }
    ++stats_.retries;  // the software retransmission below
  }
}

proto::Status CrazyradioLink::send(const crtp::Packet& packet) {
  auto bytes = crtp::serialize(packet);
  if (!bytes) return bytes.error();
  return transmit(std::move(*bytes));
}

proto::Result<std::optional<crtp::Packet>> CrazyradioLink::receive(int) {
  // Downlink data only ever arrives with an ACK, so there is nothing to wait for here.
  if (inbox_.empty()) return std::optional<crtp::Packet>{};
  crtp::Packet p = std::move(inbox_.front());
  inbox_.pop_front();
  return std::optional<crtp::Packet>{std::move(p)};
}

proto::Status CrazyradioLink::idle(double now_s) {
  const bool backing_off = empty_acks_in_row_ >= timing_.empty_acks_before_backoff;
  if (backing_off && now_s - last_poll_s_ < timing_.backoff_poll_s) return proto::ok_status();
  last_poll_s_ = now_s;
  return transmit({0xFF});
}

}  // namespace pogo::link
