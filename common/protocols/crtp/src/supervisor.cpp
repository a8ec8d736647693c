#include "pogo/crtp/supervisor.hpp"

#include <string>

#include "fields.hpp"

namespace pogo::crtp {

bool is_supervisor_query(std::uint8_t code) {
  return code >= static_cast<std::uint8_t>(SupervisorQuery::kCanBeArmed) &&
         code <= static_cast<std::uint8_t>(SupervisorQuery::kStateBitfield);
}

namespace detail {

namespace {
constexpr std::uint8_t kReplyBit = 0x80;
}

/// The query byte, with the reply bit for replies. Requests and replies share it, so both check it here.
template <class Io>
void query_code(Io& io, SupervisorQuery& query, std::uint8_t reply_bit) {
  std::uint8_t code = static_cast<std::uint8_t>(static_cast<std::uint8_t>(query) | reply_bit);
  if constexpr (!Io::kReading) {
    if (!is_supervisor_query(static_cast<std::uint8_t>(query))) {
      io.fail(proto::Errc::kBadValue, "query " + std::to_string(static_cast<int>(query)) + " does not exist");
    }
  }
  io.u8(code);
  if constexpr (Io::kReading) {
    if (!io.ok()) return;
    const auto bare = static_cast<std::uint8_t>(code & ~kReplyBit);
    if ((code & kReplyBit) != reply_bit || !is_supervisor_query(bare)) {
      return io.fail(proto::Errc::kBadValue, "query byte " + std::to_string(code) + " is not a known query");
    }
    query = static_cast<SupervisorQuery>(bare);
  }
}

template <class Io>
void describe(Io& io, SupervisorArm& m) {
  io.flag(m.arm, "arm");
}

template <class Io>
void describe(Io&, SupervisorRecover&) {}

template <class Io>
void describe(Io&, EmergencyStop&) {}

template <class Io>
void describe(Io&, EmergencyStopWatchdog&) {}

template <class Io>
void describe(Io& io, SupervisorInfoRequest& m) {
  query_code(io, m.query, 0);
}

template <class Io>
void describe(Io& io, SupervisorInfoReply& m) {
  query_code(io, m.query, kReplyBit);
  if (m.query == SupervisorQuery::kStateBitfield) return io.u16(m.value);
  // A single-bit answer travels as one byte.
  bool bit = m.value != 0;
  if constexpr (!Io::kReading) {
    if (m.value > 1) io.fail(proto::Errc::kOutOfRange, "single-bit answer " + std::to_string(m.value) + " is not 0 or 1");
  }
  io.flag(bit, "value");
  if constexpr (Io::kReading) m.value = bit ? 1 : 0;
}

template <class Io>
void describe(Io& io, SupervisorArmReply& m) {
  io.flag(m.success, "success");
  io.flag(m.is_armed, "is_armed");
}

template <class Io>
void describe(Io& io, SupervisorRecoverReply& m) {
  io.flag(m.success, "success");
  io.flag(m.recovered, "recovered");
}

}  // namespace detail

POGO_CRTP_MESSAGE(SupervisorArm);
POGO_CRTP_MESSAGE(SupervisorRecover);
POGO_CRTP_MESSAGE(EmergencyStop);
POGO_CRTP_MESSAGE(EmergencyStopWatchdog);
POGO_CRTP_MESSAGE(SupervisorInfoRequest);
POGO_CRTP_MESSAGE(SupervisorInfoReply);
POGO_CRTP_MESSAGE(SupervisorArmReply);
POGO_CRTP_MESSAGE(SupervisorRecoverReply);

}  // namespace pogo::crtp
