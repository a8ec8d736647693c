#pragma once
// Plain little-endian CDR (XCDR version 1, the encapsulation DDS writes and Foxglove's omgidl reader expects by
// default), for the derived channels in Foxglove's own schemas: the bytes start with the 4-byte encapsulation header
// 00 01 00 00, and every primitive is aligned to its size (at most 8) from the first byte after it. The encoders that
// drive it are generated from idl/foxglove/ (idl/codegen/emit_foxglove.py), so the layout is the schema's.

#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace pogo::foxglove {

class CdrWriter {
 public:
  CdrWriter() { bytes_ = {0x00, 0x01, 0x00, 0x00}; }

  void boolean(bool v) { u8(v ? 1 : 0); }
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v) { put(v); }
  void i32(std::int32_t v) { put(v); }
  void f64(double v) { put(v); }
  /// Length with the terminating NUL, the characters, the NUL.
  void string(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  /// A sequence's element count (its elements follow).
  void count(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }

  std::vector<std::uint8_t> take() && { return std::move(bytes_); }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  static_assert(std::endian::native == std::endian::little, "the encoder writes the host's little-endian bytes");
  static constexpr std::size_t kHeader = 4;

  template <class T>
  void put(T v) {
    const std::size_t offset = bytes_.size() - kHeader;
    bytes_.resize(bytes_.size() + (sizeof(T) - offset % sizeof(T)) % sizeof(T), 0);
    const auto at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }

  std::vector<std::uint8_t> bytes_;
};

}  // namespace pogo::foxglove
