#include "pogo/crtp/link.hpp"

#include <string>

#include "fields.hpp"
#include "pogo/crtp/link_quality.hpp"

namespace pogo::crtp {

namespace detail {

template <class Io>
void describe(Io&, NullPacket&) {}

template <class Io>
void describe(Io& io, LinkEcho& m) {
  io.bytes(m.data);
}

template <class Io>
void describe(Io& io, SafelinkRequest& m) {
  io.flag(m.enable, "enable");
}

// Tagged fields with no length byte: an unknown tag cannot be skipped, so it fails the packet.
template <class Io>
void describe(Io& io, RadioLinkStatus& m) {
  if constexpr (Io::kReading) {
    while (io.ok() && io.remaining() > 0) {
      std::uint8_t tag = 0;
      io.u8(tag);
      if (tag == kLinkStatusRssiTag && !m.uplink_rssi_dbm) {
        std::uint8_t minus_dbm = 0;
        io.u8(minus_dbm);
        m.uplink_rssi_dbm = -static_cast<int>(minus_dbm);
      } else if (tag == kLinkStatusBatteryTag && !m.battery_mv) {
        std::uint32_t mv = 0;
        io.u32(mv);
        m.battery_mv = mv;
      } else {
        io.fail(proto::Errc::kBadValue, "unknown or repeated status tag " + std::to_string(tag));
      }
    }
  } else {
    if (m.uplink_rssi_dbm) {
      if (*m.uplink_rssi_dbm < -255 || *m.uplink_rssi_dbm > 0) {
        return io.fail(proto::Errc::kOutOfRange, "uplink_rssi_dbm " + std::to_string(*m.uplink_rssi_dbm) +
                                                     " is outside -255..0");
      }
      io.u8(kLinkStatusRssiTag);
      io.u8(static_cast<std::uint8_t>(-*m.uplink_rssi_dbm));
    }
    if (m.battery_mv) {
      io.u8(kLinkStatusBatteryTag);
      io.u32(*m.battery_mv);
    }
  }
}

}  // namespace detail

POGO_CRTP_MESSAGE(NullPacket);
POGO_CRTP_MESSAGE(LinkEcho);
POGO_CRTP_MESSAGE(SafelinkRequest);
POGO_CRTP_MESSAGE(RadioLinkStatus);

void LinkQualityMeter::record(bool acked, unsigned retries) {
  constexpr unsigned kMaxScore = 10;
  const auto score = static_cast<std::uint8_t>(acked && retries < kMaxScore ? kMaxScore - retries : 0);
  if (count_ == kWindow) {
    sum_ -= scores_[next_];
  } else {
    ++count_;
  }
  scores_[next_] = score;
  sum_ += score;
  next_ = (next_ + 1) % kWindow;
}

std::optional<double> LinkQualityMeter::percent() const {
  if (count_ == 0) return std::nullopt;
  return 10.0 * sum_ / static_cast<double>(count_);
}

}  // namespace pogo::crtp
