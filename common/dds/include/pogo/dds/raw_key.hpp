#pragma once
// The instance key of a serialized sample, found in its CDR bytes without the compiled type, so that a
// raw writer (playback) tells instances apart exactly as the typed writers of the graph do.
//
// What Fast DDS 2.9 generated types (fastddsgen 2.x getKey) compute: the key members serialized in
// big-endian CDR, aligned from the start of the key buffer; when the key's maximum serialized size is
// at most 16 bytes that buffer, zero-padded, is the 16-byte key hash, otherwise (or when MD5 is forced)
// its MD5 digest. Our topics are keyed by one leading member (`@key unsigned short vehicle_id` or
// `@key string<64> service`), so that is what a layout describes; anything else is refused by name.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "pogo/protocols/result.hpp"

namespace pogo::dds {

using KeyHash = std::array<std::uint8_t, 16>;

struct KeyLayout {
  enum class Kind {
    kNone,             ///< unkeyed type
    kOpaque,           ///< keyed, layout unknown: no hash is computed (a reader relies on the writer's)
    kLeadingInteger,   ///< the first member, an integer (or boolean / octet / char) of size_bytes
    kLeadingString,    ///< the first member, a string of at most string_bound characters (0: unbounded)
  };
  Kind kind = Kind::kNone;
  std::uint32_t size_bytes = 0;
  std::uint32_t string_bound = 0;

  bool keyed() const { return kind != Kind::kNone; }
  static KeyLayout none() { return {}; }
  static KeyLayout opaque() { return {Kind::kOpaque, 0, 0}; }
  /// Throws std::invalid_argument unless size_bytes is 1, 2, 4 or 8.
  static KeyLayout leading_integer(std::uint32_t size_bytes);
  static KeyLayout leading_string(std::uint32_t bound) { return {Kind::kLeadingString, 0, bound}; }

  friend bool operator==(const KeyLayout&, const KeyLayout&) = default;
};

/// The bound fastddsgen assumes for an unbounded string when it sizes key buffers.
inline constexpr std::uint32_t kUnboundedStringKeyBound = 255;

/// The key layout of struct `type_name` (fully scoped, e.g. "pogo::msg::MocapPose"; matched by its last
/// component) in a self-contained IDL text such as an MCAP omgidl schema. kNone when no member carries
/// @key; kBadValue when the struct is missing or ambiguous, derives from another, or its key is not one
/// leading integer or string member.
pogo::proto::Result<KeyLayout> key_layout_from_idl(std::string_view idl, std::string_view type_name);

/// The key hash of one serialized sample (4-byte encapsulation header first, CDR or CDR big-endian).
/// kTruncated when the bytes end inside the key, kBadValue for a bad encapsulation or string, and for
/// kNone / kOpaque layouts (there is no hash to compute).
/// The first member of a CDR sample (encapsulation header first; plain CDR, either byte order) read as a string: the
/// characters before its first NUL, as the typed reader keeps them. An error for anything else.
struct LeadingString {
  std::string_view chars;  ///< into the sample
  bool little_endian = true;
};
pogo::proto::Result<LeadingString> leading_string(std::span<const std::uint8_t> cdr);

pogo::proto::Result<KeyHash> key_hash(const KeyLayout& layout, std::span<const std::uint8_t> cdr,
                                      bool force_md5 = false);

}  // namespace pogo::dds
