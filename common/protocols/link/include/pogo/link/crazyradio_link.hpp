#pragma once
// radio://DEVICE/CHANNEL/RATE/ADDRESS over a Crazyradio PA / 2.0.
//
// The radio is half-duplex from the host's side: the vehicle can only answer inside the ACK of a packet
// the host sends. So send() transmits and reads the ACK (queuing any downlink packet for receive()),
// retransmitting an unacknowledged packet until it is acknowledged; after 100 unacknowledged
// transmissions in a row the link is declared lost, as cflib does. When the host has nothing to send,
// idle() polls with null packets: at once while the vehicle keeps answering, every 10 ms after 10 empty
// ACKs in a row; in that back-off the period restarts at each packet sent since the previous call (its ACK was a poll
// too). Safelink (toggle bits in the header) drops duplicated packets in both directions.
//
// Several links may share one dongle (shared_radio.hpp: the dongle is switched to each vehicle's address per packet).
// On a shared dongle a packet is retransmitted at most shared_attempts_per_send times before send() gives up on it
// (kTimeout; the link is still lost only after lost_after_unacked in a row): otherwise one vehicle out of range would
// hold the radio for a hundred transmissions and every other vehicle on it past the firmware's setpoint watchdog. A
// setpoint given up on is superseded by the next one anyway. With safelink, a packet given up on may have arrived with
// only its ACK lost, and the firmware then expects the other toggle: the next send first sends a null packet, which
// either lands or is taken for that duplicate, and both ends agree on the toggles again.

#include <deque>
#include <memory>

#include "pogo/link/link.hpp"
#include "pogo/link/shared_radio.hpp"
#include "pogo/link/uri.hpp"
#include "pogo/link/usb_transport.hpp"

namespace pogo::link {

struct RadioTiming {
  int usb_timeout_ms = 100;
  int lost_after_unacked = 100;   ///< consecutive unacknowledged transmissions
  int empty_acks_before_backoff = 10;
  double backoff_poll_s = 0.010;
  int safelink_attempts = 10;
  int shared_attempts_per_send = 3;  ///< transmissions of one packet on a dongle shared with other links
};

class CrazyradioLink final : public Link {
 public:
  /// Configures a dongle of its own (channel, address, rate, power, retries, ACKs) and negotiates safelink.
  static proto::Result<std::unique_ptr<CrazyradioLink>> open(std::unique_ptr<UsbTransport> usb, const RadioUri& uri,
                                                             const RadioTiming& timing = {});
  /// The same on a dongle that other links may share.
  static proto::Result<std::unique_ptr<CrazyradioLink>> open(std::shared_ptr<SharedRadio> radio, const RadioUri& uri,
                                                             const RadioTiming& timing = {});

  proto::Status send(const crtp::Packet& packet) override;
  proto::Result<std::optional<crtp::Packet>> receive(int timeout_ms) override;
  proto::Status idle(double now_s) override;
  LinkStats stats() const override { return stats_; }
  std::string uri() const override { return to_string(Uri{uri_}); }
  ~CrazyradioLink() override { radio_->remove_user(); }
  bool safelink() const { return safelink_; }

 private:
  CrazyradioLink(std::shared_ptr<SharedRadio> radio, const RadioUri& uri, const RadioTiming& timing)
      : radio_(std::move(radio)), uri_(uri), timing_(timing) {}

  void negotiate_safelink();
  proto::Status transmit(std::vector<std::uint8_t> bytes);

  std::shared_ptr<SharedRadio> radio_;
  RadioUri uri_;
  RadioTiming timing_;
  LinkStats stats_;
  std::deque<crtp::Packet> inbox_;
  bool safelink_ = false;
  std::uint8_t up_toggle_ = 0;
  std::uint8_t down_toggle_ = 0;
  int unacked_in_row_ = 0;
  int empty_acks_in_row_ = 0;
  double last_poll_s_ = -1e300;
  bool sent_since_idle_ = false;  ///< a packet went out since the last idle(): its ACK was a poll
  bool resync_ = false;           ///< safelink: a packet was given up on; a null packet goes first
};

}  // namespace pogo::link
