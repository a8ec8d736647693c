#include "pogo/crtp/platform.hpp"

#include <algorithm>

#include "fields.hpp"

namespace pogo::crtp {

namespace detail {

template <class Io>
void describe(Io& io, LinkSourceRequest& m) {
  io.bytes(m.bytes);
}

template <class Io>
void describe(Io& io, LinkSourceReply& m) {
  if constexpr (Io::kReading) {
    io.text(m.text);
    m.text.resize(std::min(m.text.size(), m.text.find('\0')));
  } else {
    if (m.text.size() > kLinkSourceBytes || m.text.find('\0') != std::string::npos) {
      return io.fail(proto::Errc::kBadValue, "the source text must be at most 30 characters, none of them NUL");
    }
    std::vector<std::uint8_t> padded(kLinkSourceBytes, 0);
    std::copy(m.text.begin(), m.text.end(), padded.begin());
    io.bytes(padded);
  }
}

// The firmware takes any non-zero byte as true.
template <class Io>
void lenient_flag(Io& io, bool& v) {
  std::uint8_t raw = v ? 1 : 0;
  io.u8(raw);
  if constexpr (Io::kReading) v = raw != 0;
}

// A flag the reply may end before.
template <class Io>
void optional_flag(Io& io, std::optional<bool>& v, const char* name) {
  if constexpr (Io::kReading) {
    if (!io.ok() || io.remaining() == 0) return;
    v.emplace(false);
  } else {
    if (!v) return;
  }
  io.flag(*v, name);
}

template <class Io>
void describe(Io& io, PlatformContinuousWave& m) {
  lenient_flag(io, m.enable);
}

template <class Io>
void describe(Io& io, PlatformArmRequest& m) {
  lenient_flag(io, m.arm);
}

template <class Io>
void describe(Io&, PlatformRecoverRequest&) {}

template <class Io>
void describe(Io& io, PlatformUserNotification& m) {
  lenient_flag(io, m.success);
}

template <class Io>
void describe(Io& io, PlatformArmReply& m) {
  io.flag(m.success, "success");
  optional_flag(io, m.is_armed, "is_armed");
}

template <class Io>
void describe(Io& io, PlatformRecoverReply& m) {
  io.flag(m.success, "success");
  optional_flag(io, m.recovered, "recovered");
}

template <class Io>
void describe(Io&, PlatformEmptyReply&) {}

template <class Io, std::uint8_t C>
void describe(Io&, PlatformVersionRequest<C>&) {}

template <class Io>
void describe(Io& io, ProtocolVersionReply& m) {
  io.i32(m.version);
}

template <class Io>
void describe(Io& io, FirmwareVersionReply& m) {
  io.text(m.text);
}

template <class Io>
void describe(Io& io, DeviceTypeReply& m) {
  io.text(m.text);
}

}  // namespace detail

POGO_CRTP_MESSAGE(LinkSourceRequest);
POGO_CRTP_MESSAGE(LinkSourceReply);
POGO_CRTP_MESSAGE(ProtocolVersionRequest);
POGO_CRTP_MESSAGE(FirmwareVersionRequest);
POGO_CRTP_MESSAGE(DeviceTypeRequest);
POGO_CRTP_MESSAGE(ProtocolVersionReply);
POGO_CRTP_MESSAGE(FirmwareVersionReply);
POGO_CRTP_MESSAGE(DeviceTypeReply);
POGO_CRTP_MESSAGE(PlatformContinuousWave);
POGO_CRTP_MESSAGE(PlatformArmRequest);
POGO_CRTP_MESSAGE(PlatformRecoverRequest);
POGO_CRTP_MESSAGE(PlatformUserNotification);
POGO_CRTP_MESSAGE(PlatformArmReply);
POGO_CRTP_MESSAGE(PlatformRecoverReply);
POGO_CRTP_MESSAGE(PlatformEmptyReply);

}  // namespace pogo::crtp
