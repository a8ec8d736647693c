#include "pogo/crtp/mem.hpp"

#include <string>

#include "fields.hpp"

namespace pogo::crtp {

namespace detail {

namespace {

// Raw bytes from here to the end, within [min_bytes, max_bytes].
template <class Io>
void bounded_bytes(Io& io, std::vector<std::uint8_t>& b, std::size_t min_bytes, std::size_t max_bytes, const char* what) {
  const auto check = [&] {
    if (b.size() < min_bytes || b.size() > max_bytes) {
      io.fail(proto::Errc::kBadValue, std::string(what) + " of " + std::to_string(b.size()) + " bytes, not " +
                                          std::to_string(min_bytes) + " to " + std::to_string(max_bytes));
    }
  };
  if constexpr (!Io::kReading) check();
  io.bytes(b);
  if constexpr (Io::kReading) {
    if (io.ok()) check();
  }
}

}  // namespace

template <class Io>
void describe(Io&, MemCountRequest&) {}

template <class Io>
void describe(Io& io, MemCountReply& m) {
  io.u8(m.count);
}

template <class Io>
void describe(Io& io, MemDetailsRequest& m) {
  io.u8(m.id);
}

// The details are absent when the firmware found no memory for the id: the reply ends after it.
template <class Io>
void describe(Io& io, MemDetailsReply& m) {
  io.u8(m.id);
  if constexpr (Io::kReading) {
    if (!io.ok() || io.remaining() == 0) return;
    m.details.emplace();
  } else {
    if (!m.details) return;
  }
  MemDetails& d = *m.details;
  io.u8(d.type);
  io.u32(d.size);
  if constexpr (Io::kReading) {
    if (io.ok() && io.remaining() != 8 && io.remaining() != 12) {
      return io.fail(proto::Errc::kBadValue, "a serial of " + std::to_string(io.remaining()) + " bytes, not 8 or 12");
    }
  } else {
    if (d.serial.size() != 8 && d.serial.size() != 12) {
      return io.fail(proto::Errc::kBadValue, "a serial of " + std::to_string(d.serial.size()) + " bytes, not 8 or 12");
    }
  }
  io.bytes(d.serial);
}

template <class Io>
void describe(Io& io, MemReadRequest& m) {
  io.u8(m.id);
  io.u32(m.address);
  io.u8(m.length);
  if (io.ok() && m.length > kMemMaxRead) {
    io.fail(proto::Errc::kOutOfRange, "a read of " + std::to_string(m.length) + " bytes, at most " + std::to_string(kMemMaxRead) + " fit a reply");
  }
}

template <class Io>
void describe(Io& io, MemReadReply& m) {
  io.u8(m.id);
  io.u32(m.address);
  io.u8(m.status);
  bounded_bytes(io, m.data, 0, m.status == 0 ? kMemMaxRead : 0, "read data");
}

template <class Io>
void describe(Io& io, MemWriteRequest& m) {
  io.u8(m.id);
  io.u32(m.address);
  bounded_bytes(io, m.data, 1, kMemMaxWrite, "write data");
}

template <class Io>
void describe(Io& io, MemWriteReply& m) {
  io.u8(m.id);
  io.u32(m.address);
  io.u8(m.status);
}

}  // namespace detail

POGO_CRTP_MESSAGE(MemCountRequest);
POGO_CRTP_MESSAGE(MemCountReply);
POGO_CRTP_MESSAGE(MemDetailsRequest);
POGO_CRTP_MESSAGE(MemDetailsReply);
POGO_CRTP_MESSAGE(MemReadRequest);
POGO_CRTP_MESSAGE(MemReadReply);
POGO_CRTP_MESSAGE(MemWriteRequest);
POGO_CRTP_MESSAGE(MemWriteReply);

}  // namespace pogo::crtp
