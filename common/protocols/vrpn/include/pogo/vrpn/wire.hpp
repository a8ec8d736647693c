#pragma once
// The VRPN wire format (VRPN 07.35 over TCP), as a pure codec: no sockets, no clock.
//
// Layout, all integers and doubles big-endian:
// - handshake: each side sends a 24-byte cookie "vrpn: ver. 07.35  L" + NUL padding, where L is the
//   remote log mode digit '0'..'3'; peers are compatible when the major version (07) matches.
// - every later message: a 24-byte header of int32 {length, tv_sec, tv_usec, sender, type} and a
//   sequence number in the four padding bytes, then the body zero-padded to a multiple of 8 bytes.
//   length = 24 + the unpadded body size, so the padding is never counted.
// - negative type ids are system messages; sender and type ids >= 0 are per-connection numbers that
//   each side announces with sender/type descriptions.
//
// Every decoder is total: bad input yields an Error, never an exception, an out-of-bounds read or an
// allocation sized by an untrusted field.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::vrpn {

using proto::Errc;
using proto::Error;
using proto::Result;
using proto::Status;

inline constexpr std::uint16_t kDefaultPort = 3883;
inline constexpr std::size_t kAlign = 8;
inline constexpr std::size_t kCookieSize = 24;
inline constexpr std::size_t kHeaderSize = 24;
/// Our cap on one message, header included. VRPN's own TCP buffers are 64000 bytes.
inline constexpr std::size_t kMaxMessageBytes = 64 * 1024;
/// VRPN stores names in char[100] and rejects description bodies (int32 length + name + NUL) above it.
inline constexpr std::size_t kMaxDescriptionBody = 100;
inline constexpr std::size_t kMaxNameLength = kMaxDescriptionBody - 4 - 1;
/// VRPN's translation tables hold ids 0..1999; a peer announcing more is broken.
inline constexpr std::int32_t kMaxRemoteId = 1999;

inline constexpr std::string_view kMagic = "vrpn: ver. 07.35";
inline constexpr int kMajorVersion = 7;
inline constexpr int kMinorVersion = 35;

/// System message type ids.
namespace system_type {
inline constexpr std::int32_t kSenderDescription = -1;
inline constexpr std::int32_t kTypeDescription = -2;
inline constexpr std::int32_t kUdpDescription = -3;
inline constexpr std::int32_t kLogDescription = -4;
inline constexpr std::int32_t kDisconnect = -5;
}  // namespace system_type

/// Names every vrpn_Connection registers first, so they take ids 0 (sender) and 0..3 (types).
inline constexpr std::string_view kControlSender = "VRPN Control";
inline constexpr std::array<std::string_view, 4> kConnectionTypes = {
    "VRPN_Connection_Got_First_Connection", "VRPN_Connection_Got_Connection",
    "VRPN_Connection_Dropped_Connection", "VRPN_Connection_Dropped_Last_Connection"};
inline constexpr std::string_view kPosQuatType = "vrpn_Tracker Pos_Quat";

/// Rounds up to the 8-byte alignment VRPN keeps for doubles.
constexpr std::size_t padded(std::size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

// ---- handshake ---------------------------------------------------------------------------------

struct Cookie {
  int major = kMajorVersion;
  int minor = kMinorVersion;
  int log_mode = 0;  ///< bit 0: the peer asks us to log incoming, bit 1: outgoing
  bool operator==(const Cookie&) const = default;
};

/// Our cookie (07.35). log_mode outside 0..3 is kOutOfRange.
Result<std::array<std::uint8_t, kCookieSize>> encode_cookie(int log_mode = 0);

/// Parses a peer's 24 bytes. kTruncated if fewer, kBadValue if it is not a VRPN cookie, kBadVersion
/// if the major version differs (a different minor version is accepted, as VRPN does). The padding
/// after the log-mode digit is not checked, as VRPN does not check it.
Result<Cookie> decode_cookie(std::span<const std::uint8_t> bytes);

// ---- framing -----------------------------------------------------------------------------------

/// A struct timeval as VRPN sends it: whatever the sender's clock said, passed through unchecked.
struct TimeVal {
  std::int32_t sec = 0;
  std::int32_t usec = 0;
  bool operator==(const TimeVal&) const = default;
};

struct Header {
  std::uint32_t body_bytes = 0;  ///< unpadded
  TimeVal time;
  std::int32_t sender = 0;
  std::int32_t type = 0;
  bool operator==(const Header&) const = default;
  /// Header plus padded body: what this message occupies on the wire.
  std::size_t wire_bytes() const { return kHeaderSize + padded(body_bytes); }
};

struct MessageView {
  TimeVal time;
  std::int32_t sender = 0;
  std::int32_t type = 0;
  std::span<const std::uint8_t> body;
};

struct Message {
  TimeVal time;
  std::int32_t sender = 0;
  std::int32_t type = 0;
  std::vector<std::uint8_t> body;  ///< unpadded
  MessageView view() const { return {time, sender, type, body}; }
  bool operator==(const Message&) const = default;
};

/// Header + body + zero padding. The sequence number goes where VRPN puts it (header bytes 20..23);
/// receivers ignore it. kOversized if the whole message would exceed kMaxMessageBytes.
Result<std::vector<std::uint8_t>> encode_message(const MessageView& m, std::uint32_t sequence = 0);

/// Reads the first 24 bytes. kTruncated if fewer; kBadValue if the length is below the header size;
/// kOversized if the message would exceed max_message_bytes.
Result<Header> decode_header(std::span<const std::uint8_t> bytes,
                             std::size_t max_message_bytes = kMaxMessageBytes);

/// Decodes exactly one message: bytes must be its whole wire image (header, body, padding).
Result<Message> decode_message(std::span<const std::uint8_t> bytes,
                               std::size_t max_message_bytes = kMaxMessageBytes);

// ---- system messages ---------------------------------------------------------------------------

/// A sender (type -1) or type (type -2) description: the header's sender field carries the id being
/// described; the body is int32 (name length + 1), the name and a NUL.
struct SenderDescription {
  std::int32_t id = 0;
  std::string name;
  bool operator==(const SenderDescription&) const = default;
};
struct TypeDescription {
  std::int32_t id = 0;
  std::string name;
  bool operator==(const TypeDescription&) const = default;
};
/// Type -3: "send your UDP to host:port"; the port travels in the sender field, the host in the body.
struct UdpDescription {
  std::string host;
  std::uint16_t port = 0;
  bool operator==(const UdpDescription&) const = default;
};
/// Type -4: remote logging request; the mode (0..3) travels in the sender field.
struct LogDescription {
  std::int32_t mode = 0;
  std::string incoming_name;
  std::string outgoing_name;
  bool operator==(const LogDescription&) const = default;
};
/// Type -5: the peer's ids are void (VRPN writes it into log files on a drop).
struct Disconnect {
  bool operator==(const Disconnect&) const = default;
};

using SystemMessage = std::variant<SenderDescription, TypeDescription, UdpDescription, LogDescription, Disconnect>;

/// kUnknownType for a type id >= 0 or a system id we do not know; kBadValue/kTruncated/kOversized
/// for a malformed body.
Result<SystemMessage> decode_system_message(const MessageView& m);

/// A sender or type name VRPN can carry: 1..kMaxNameLength characters, no NUL.
Status validate_name(std::string_view name);

/// The whole framed description message. kOversized for a name above kMaxNameLength, kBadValue for an
/// empty name, a NUL inside it or an id outside 0..kMaxRemoteId.
Result<std::vector<std::uint8_t>> encode_sender_description(std::int32_t id, std::string_view name, TimeVal time,
                                                            std::uint32_t sequence = 0);
Result<std::vector<std::uint8_t>> encode_type_description(std::int32_t id, std::string_view name, TimeVal time,
                                                          std::uint32_t sequence = 0);

// ---- tracker -----------------------------------------------------------------------------------

/// Body of "vrpn_Tracker Pos_Quat": int32 sensor, int32 padding, float64 pos[3], float64 quat[4].
inline constexpr std::size_t kPosQuatBodyBytes = 64;

struct PosQuat {
  std::int32_t sensor = 0;
  std::array<double, 3> position_m{};
  std::array<double, 4> quat_xyzw{0.0, 0.0, 0.0, 1.0};
  bool operator==(const PosQuat&) const = default;
};

/// The padding word repeats the sensor, as vrpn_Tracker::encode_to does. kNonFinite for NaN/inf.
Result<std::vector<std::uint8_t>> encode_pos_quat(const PosQuat& p);

/// kTruncated below 64 bytes, kOversized above (vrpn_Tracker_Remote demands exactly 64), kBadValue for a
/// NaN or infinite field. The padding word is ignored.
Result<PosQuat> decode_pos_quat(std::span<const std::uint8_t> body);

/// The sender name a device name announces: "cf1@host:3883" -> "cf1" (VRPN's service name).
std::string_view service_name(std::string_view device);

}  // namespace pogo::vrpn
