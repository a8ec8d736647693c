#pragma once
// A fake Crazyradio that answers like the dongle: it records the vendor requests, and answers each
// bulk OUT with a status byte (bit 0 ACK, bits 7..4 retries) and the next queued downlink packet.
// It can drop ACKs, echo the safelink request, and apply the firmware's safelink toggles.

#include <deque>
#include <vector>

#include "pogo/link/usb_transport.hpp"

namespace pogo::link::test {

struct FakeRadioState {
  std::vector<std::pair<RadioRequest, std::uint16_t>> requests;
  std::vector<std::uint8_t> address;
  std::vector<std::vector<std::uint8_t>> sent;  ///< every bulk OUT, as transmitted
  std::deque<std::vector<std::uint8_t>> downlink;
  int drop_acks = 0;          ///< the next n transmissions go unacknowledged
  bool vehicle_present = true;
  bool safelink_capable = true;
  int hardware_retries = 0;
  bool safelink_on = false;
  int expected_up = 0;        ///< the firmware's view of the uplink toggle
  int down = 0;               ///< toggle put on the next downlink packet
  int duplicates_dropped = 0; ///< uplink packets the firmware saw twice
};

class FakeCrazyradio final : public UsbTransport {
 public:
  explicit FakeCrazyradio(FakeRadioState& s) : s_(s) {}

  proto::Status control_out(RadioRequest request, std::uint16_t value, std::span<const std::uint8_t> data) override {
    s_.requests.emplace_back(request, value);
    if (request == RadioRequest::kSetAddress) s_.address.assign(data.begin(), data.end());
    return proto::ok_status();
  }

  proto::Status bulk_out(std::span<const std::uint8_t> data, int) override {
    s_.sent.emplace_back(data.begin(), data.end());
    answer_.clear();
    const bool acked = s_.vehicle_present && s_.drop_acks == 0;
    if (s_.drop_acks > 0) --s_.drop_acks;
    answer_.push_back(static_cast<std::uint8_t>((acked ? 1 : 0) | (s_.hardware_retries << 4)));
    if (!acked) return proto::ok_status();
    const bool safelink_request = data.size() == 3 && data[0] == 0xFF && data[1] == 0x05 && data[2] == 0x01;
    if (safelink_request) {
      if (s_.safelink_capable) {
        s_.safelink_on = true;
        answer_.insert(answer_.end(), data.begin(), data.end());
      }
      return proto::ok_status();
    }
    if (s_.safelink_on) {
      const int up = (data[0] >> 3) & 1;
      if (up != s_.expected_up) {
        ++s_.duplicates_dropped;
        return proto::ok_status();
      }
      s_.expected_up ^= 1;
    }
    if (!s_.downlink.empty()) {
      std::vector<std::uint8_t> p = s_.downlink.front();
      s_.downlink.pop_front();
      if (s_.safelink_on) {
        p[0] = static_cast<std::uint8_t>((p[0] & 0xFB) | (s_.down << 2));
        s_.down ^= 1;
      }
      answer_.insert(answer_.end(), p.begin(), p.end());
    }
    return proto::ok_status();
  }

  proto::Result<std::size_t> bulk_in(std::span<std::uint8_t> buf, int) override {
    std::copy(answer_.begin(), answer_.end(), buf.begin());
    return answer_.size();
  }

 private:
  FakeRadioState& s_;
  std::vector<std::uint8_t> answer_;
};

}  // namespace pogo::link::test
