#pragma once
// Little-endian serialization of the MCAP primitive types: integers, String (uint32 length + bytes),
// Bytes with a uint32 or uint64 length, and the Map and Array containers (uint32 byte length).

#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pogo::mcap::detail {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void raw(std::string_view s) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
    out_.insert(out_.end(), p, p + s.size());
  }
  /// String and uint32-prefixed Bytes share this layout.
  void string(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s);
  }
  void string_map(const std::map<std::string, std::string>& m);
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m);
  /// Reserves a uint32 length at the current position; finish_length32 fills it with the bytes since.
  std::size_t begin_length32() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void finish_length32(std::size_t at);
  std::size_t size() const { return out_.size(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

/// A bounded cursor: every read checks the remaining length and, once one fails, all later reads fail
/// too, so a decoder may read all its fields and test ok() once.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::span<const std::uint8_t> bytes(std::uint64_t n);
  std::string string();
  std::span<const std::uint8_t> bytes32() { return bytes(u32()); }
  std::span<const std::uint8_t> bytes64() { return bytes(u64()); }
  std::map<std::string, std::string> string_map();
  std::map<std::uint16_t, std::uint64_t> u16_u64_map();

  bool ok() const { return ok_; }
  std::size_t remaining() const { return ok_ ? in_.size() - pos_ : 0; }
  std::size_t position() const { return pos_; }

 private:
  std::uint64_t le(int n);
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

inline std::uint64_t load_u64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace pogo::mcap::detail
