#pragma once
// Fake Crazyradios that answer like the dongle: they record the vendor requests, and answer each
// bulk OUT with a status byte (bit 0 ACK, bits 7..4 retries) and the vehicle's next queued downlink packet.
// A vehicle can drop ACKs, echo the safelink request, and apply the firmware's safelink toggles.

#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "pogo/link/usb_transport.hpp"

namespace pogo::link::test {

struct FakeRadioState {
  std::vector<std::pair<RadioRequest, std::uint16_t>> requests;
  std::vector<std::uint8_t> address;
  std::vector<std::vector<std::uint8_t>> sent;  ///< every bulk OUT, as transmitted
  std::deque<std::vector<std::uint8_t>> downlink;
  int drop_acks = 0;          ///< the next n transmissions go unacknowledged
  int lose_acks = 0;          ///< the next n transmissions arrive, but their ACK is lost
  std::vector<std::vector<std::uint8_t>> delivered;  ///< what the firmware took (not a duplicate, not a null packet)
  bool vehicle_present = true;
  bool safelink_capable = true;
  int hardware_retries = 0;
  bool safelink_on = false;
  int expected_up = 0;        ///< the firmware's view of the uplink toggle
  int down = 0;               ///< toggle put on the next downlink packet
  int duplicates_dropped = 0; ///< uplink packets the firmware saw twice
};

/// The vehicle's side of one transmission: the dongle's answer (status byte, then the downlink packet, if any).
inline std::vector<std::uint8_t> vehicle_answer(FakeRadioState& s, std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> answer;
  answer.reserve(64);  // the dongle's IN packet; also spares GCC 12 a false -Warray-bounds on the inserts below
  const bool acked = s.vehicle_present && s.drop_acks == 0;
  if (s.drop_acks > 0) --s.drop_acks;
  answer.push_back(static_cast<std::uint8_t>((acked ? 1 : 0) | (s.hardware_retries << 4)));
  if (!acked) return answer;
  const bool safelink_request = data.size() == 3 && data[0] == 0xFF && data[1] == 0x05 && data[2] == 0x01;
  if (safelink_request) {
    if (s.safelink_capable) {
      s.safelink_on = true;
      answer.insert(answer.end(), data.begin(), data.end());
    }
    return answer;
  }
  const bool ack_lost = s.lose_acks > 0;
  if (ack_lost) {
    --s.lose_acks;
    answer[0] = static_cast<std::uint8_t>(answer[0] & ~1);  // the vehicle got it; the host does not hear so
  }
  if (s.safelink_on) {
    const int up = (data[0] >> 3) & 1;
    if (up != s.expected_up) {
      ++s.duplicates_dropped;
      return answer;
    }
    s.expected_up ^= 1;
  }
  const bool null_packet = data.size() == 1 && (data[0] & 0xF3) == 0xF3;  // port 15 channel 3, whatever the toggles
  if (!null_packet) s.delivered.emplace_back(data.begin(), data.end());
  if (ack_lost) return answer;
  if (!s.downlink.empty()) {
    std::vector<std::uint8_t> p = s.downlink.front();
    s.downlink.pop_front();
    if (s.safelink_on) {
      p[0] = static_cast<std::uint8_t>((p[0] & 0xFB) | (s.down << 2));
      s.down ^= 1;
    }
    answer.insert(answer.end(), p.begin(), p.end());
  }
  return answer;
}

/// One dongle and one vehicle, whatever the address.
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
    answer_ = vehicle_answer(s_, data);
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

/// One dongle and several vehicles, each on its own channel and address: a transmission reaches the vehicle at the
/// dongle's current channel and address (none: unacknowledged); with the ACK off it reaches nobody's ACK path and is
/// recorded as a broadcast, and the dongle has nothing to read back.
struct FakeAirspace {
  struct Station {
    int channel = 80;
    std::uint64_t address = 0;
    FakeRadioState* state = nullptr;
  };
  struct Broadcast {
    int channel = 0;
    std::uint64_t address = 0;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Station> stations;
  std::vector<std::pair<RadioRequest, std::uint16_t>> requests;
  std::vector<Broadcast> broadcasts;
  int channel = -1;
  std::uint64_t address = 0;
  bool ack = true;
  int reads_without_answer = 0;  ///< bulk IN after an unacknowledged (broadcast) OUT: the real dongle would time out
};

class FakeSharedCrazyradio final : public UsbTransport {
 public:
  explicit FakeSharedCrazyradio(FakeAirspace& a) : a_(a) {}

  proto::Status control_out(RadioRequest request, std::uint16_t value, std::span<const std::uint8_t> data) override {
    a_.requests.emplace_back(request, value);
    if (request == RadioRequest::kSetChannel) a_.channel = value;
    if (request == RadioRequest::kAckEnable) a_.ack = value != 0;
    if (request == RadioRequest::kSetAddress) {
      a_.address = 0;
      for (const auto b : data) a_.address = (a_.address << 8) | b;
    }
    return proto::ok_status();
  }

  proto::Status bulk_out(std::span<const std::uint8_t> data, int) override {
    answer_.reset();
    if (!a_.ack) {
      a_.broadcasts.push_back({a_.channel, a_.address, std::vector<std::uint8_t>(data.begin(), data.end())});
      return proto::ok_status();
    }
    answer_ = std::vector<std::uint8_t>{0x00};  // nobody there: no ACK
    for (auto& st : a_.stations) {
      if (st.channel == a_.channel && st.address == a_.address) {
        st.state->sent.emplace_back(data.begin(), data.end());
        answer_ = vehicle_answer(*st.state, data);
      }
    }
    return proto::ok_status();
  }

  proto::Result<std::size_t> bulk_in(std::span<std::uint8_t> buf, int) override {
    if (!answer_) {
      ++a_.reads_without_answer;
      return proto::make_error(proto::Errc::kTimeout, "no IN transaction after an unacknowledged packet");
    }
    std::copy(answer_->begin(), answer_->end(), buf.begin());
    return answer_->size();
  }

 private:
  FakeAirspace& a_;
  std::optional<std::vector<std::uint8_t>> answer_;
};

}  // namespace pogo::link::test
