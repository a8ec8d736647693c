#include "pogo/link/crazyradio_link.hpp"

#include <array>
#include <utility>

namespace pogo::link {
namespace {

using proto::Errc;
using proto::make_error;

const std::array<std::uint8_t, 3> kSafelinkRequest{0xFF, 0x05, 0x01};

}  // namespace

proto::Result<std::unique_ptr<CrazyradioLink>> CrazyradioLink::open(std::unique_ptr<UsbTransport> usb, const RadioUri& uri,
                                                                     const RadioTiming& timing) {
  auto radio = SharedRadio::open(std::move(usb), timing.usb_timeout_ms);
  if (!radio) return radio.error();
  return open(std::move(*radio), uri, timing);
}

proto::Result<std::unique_ptr<CrazyradioLink>> CrazyradioLink::open(std::shared_ptr<SharedRadio> radio, const RadioUri& uri,
                                                                     const RadioTiming& timing) {
  if (!radio) return make_error(Errc::kIo, "no Crazyradio");
  if (auto s = radio->tune(uri); !s) return s.error();
  radio->add_user();
  std::unique_ptr<CrazyradioLink> link(new CrazyradioLink(std::move(radio), uri, timing));
  if (uri.safelink) link->negotiate_safelink();
  return link;
}

void CrazyradioLink::negotiate_safelink() {
  for (int i = 0; i < timing_.safelink_attempts && !safelink_; ++i) {
    const auto a = radio_->exchange(uri_, kSafelinkRequest);
    if (a && a->acked && a->downlink.size() == kSafelinkRequest.size() &&
        std::equal(kSafelinkRequest.begin(), kSafelinkRequest.end(), a->downlink.begin())) {
      safelink_ = true;
    }
  }
}

proto::Status CrazyradioLink::transmit(std::vector<std::uint8_t> bytes) {
  if (stats_.link_lost) return make_error(Errc::kLinkLost, "the radio link is lost");
  if (std::exchange(resync_, false) && safelink_) {
    if (auto s = transmit({0xFF}); !s) return s;
  }
  ++stats_.sent;
  const int attempts = radio_->users() > 1 ? timing_.shared_attempts_per_send : 0;  // 0: until acknowledged or lost
  for (int attempt = 1;; ++attempt) {
    if (safelink_) bytes[0] = static_cast<std::uint8_t>((bytes[0] & 0xF3) | (up_toggle_ << 3) | (down_toggle_ << 2));
    const auto a = radio_->exchange(uri_, bytes);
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
    if (attempts > 0 && attempt >= attempts) {
      resync_ = true;
      return make_error(Errc::kTimeout, "a packet was not acknowledged in " + std::to_string(attempts) +
                                            " transmissions (the radio is shared: given up on, not retransmitted further)");
    }
    ++stats_.retries;  // the software retransmission below
  }
}

proto::Status CrazyradioLink::send(const crtp::Packet& packet) {
  auto bytes = crtp::serialize(packet);
  if (!bytes) return bytes.error();
  sent_since_idle_ = true;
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
  // The packets sent since the last call were polls as well: with setpoints at 60 Hz per vehicle, null packets on top
  // would double a shared radio's load for nothing.
  if (std::exchange(sent_since_idle_, false) && backing_off) last_poll_s_ = now_s;
  if (backing_off && now_s - last_poll_s_ < timing_.backoff_poll_s) return proto::ok_status();
  last_poll_s_ = now_s;
  return transmit({0xFF});
}

}  // namespace pogo::link
