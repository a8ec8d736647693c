#pragma once
// One Crazyradio dongle serving one or several vehicles. The dongle holds a single channel, data rate and address at a
// time, so a transmission to a vehicle first brings it to that vehicle's settings, sending only the vendor requests whose
// value changed (a fleet on one channel costs one address request per vehicle switch, as Crazyswarm's driver does).
//
// A broadcast goes to the Crazyflie's broadcast address kBroadcastAddress with the auto-ACK off: every Crazyflie on the
// channel hears it and none answers. The dongle has no IN transaction for an unacknowledged packet (Crazyradio USB
// protocol), so a broadcast is a bulk OUT only; the next exchange turns the ACK back on.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "pogo/link/uri.hpp"
#include "pogo/link/usb_transport.hpp"

namespace pogo::link {

/// The nRF51 firmware listens on its own address and on this one (pipe 1), where it takes packets without an ACK.
inline constexpr std::uint64_t kBroadcastAddress = 0xFFE7E7E7E7ULL;

/// What the dongle said about one transmission.
struct RadioAck {
  bool acked = false;
  int retries = 0;                     ///< the dongle's hardware retransmissions (ARC)
  std::vector<std::uint8_t> downlink;  ///< header + payload of the vehicle's answer; may be empty
};

struct SharedRadioCounters {
  std::uint64_t exchanges = 0;        ///< packets sent awaiting an ACK
  std::uint64_t broadcasts = 0;       ///< packets sent to the broadcast address
  std::uint64_t setting_changes = 0;  ///< vendor requests sent to switch channel, rate, address or ACK
};

class SharedRadio {
 public:
  /// Sets what every vehicle shares (power, hardware retries, retry delay); the per-vehicle settings follow on first use.
  static proto::Result<std::shared_ptr<SharedRadio>> open(std::unique_ptr<UsbTransport> usb, int usb_timeout_ms);

  /// Tunes the dongle to `to` (channel, rate, address; ACK on), sends `bytes` and reads the ACK.
  proto::Result<RadioAck> exchange(const RadioUri& to, std::span<const std::uint8_t> bytes);
  /// Sends `bytes` to kBroadcastAddress on `on`'s channel and rate, without ACK.
  proto::Status broadcast(const RadioUri& on, std::span<const std::uint8_t> bytes);
  /// Brings the dongle to `to`'s settings without sending (done once when a link opens, so a wrong setting fails there).
  proto::Status tune(const RadioUri& to, bool ack = true);

  /// Links opened on this dongle; a dongle with several is shared, and each link bounds its retransmissions per packet.
  int users() const { return users_; }
  void add_user() { ++users_; }
  void remove_user() { --users_; }
  const SharedRadioCounters& counters() const { return counters_; }

 private:
  SharedRadio(std::unique_ptr<UsbTransport> usb, int usb_timeout_ms) : usb_(std::move(usb)), usb_timeout_ms_(usb_timeout_ms) {}
  proto::Status set(RadioRequest request, std::uint16_t value, std::span<const std::uint8_t> data = {});

  std::unique_ptr<UsbTransport> usb_;
  int usb_timeout_ms_;
  int users_ = 0;
  // The dongle's current settings; unknown until first set.
  std::optional<int> channel_;
  std::optional<DataRate> rate_;
  std::optional<std::uint64_t> address_;
  std::optional<bool> ack_;
  SharedRadioCounters counters_;
};

}  // namespace pogo::link
