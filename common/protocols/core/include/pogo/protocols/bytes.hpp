#pragma once
// Bounds-checked reading and writing of wire formats, little- or big-endian.
//
// ByteReader failures are sticky: a decoder reads a run of fields and checks ok() once; after the
// first failure every read returns false and leaves its output untouched, and nothing is ever read
// past the end of the buffer.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace pogo::proto {

namespace detail {
template <class T>
using Uint = std::conditional_t<sizeof(T) == 1, std::uint8_t,
             std::conditional_t<sizeof(T) == 2, std::uint16_t,
             std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
}

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> data) : data_(data) {}

  template <class T>
  bool le(T& out) { return read<T>(out, false); }
  template <class T>
  bool be(T& out) { return read<T>(out, true); }

  bool skip(std::size_t n) {
    if (failed_ || n > remaining()) return fail();
    pos_ += n;
    return true;
  }
  bool bytes(std::span<std::uint8_t> out) {
    if (failed_ || out.size() > remaining()) return fail();
    if (out.empty()) return true;  // an empty span may have no storage at all: no memcpy on null
    std::memcpy(out.data(), data_.data() + pos_, out.size());
    pos_ += out.size();
    return true;
  }
  /// A NUL-terminated string of at most max_len characters before the NUL.
  bool cstring(std::string& out, std::size_t max_len) {
    if (failed_) return false;
    const std::size_t limit = std::min(remaining(), max_len + 1);
    if (limit == 0) return fail();  // nothing left (the buffer may even be null): no terminator
    const auto* start = data_.data() + pos_;
    const void* nul = std::memchr(start, 0, limit);
    if (nul == nullptr) return fail();
    const auto len = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - start);
    out.assign(reinterpret_cast<const char*>(start), len);
    pos_ += len + 1;
    return true;
  }

  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t offset() const { return pos_; }
  bool ok() const { return !failed_; }
  std::span<const std::uint8_t> rest() const { return data_.subspan(pos_); }

 private:
  bool fail() {
    failed_ = true;
    return false;
  }
  template <class T>
  bool read(T& out, bool big_endian) {
    static_assert(std::is_arithmetic_v<T>);
    if (failed_ || sizeof(T) > remaining()) return fail();
    detail::Uint<T> u = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      const std::size_t shift = big_endian ? (sizeof(T) - 1 - i) : i;
      u = static_cast<detail::Uint<T>>(u | (static_cast<detail::Uint<T>>(data_[pos_ + i]) << (8 * shift)));
    }
    pos_ += sizeof(T);
    out = std::bit_cast<T>(u);
    return true;
  }

  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

class ByteWriter {
 public:
  template <class T>
  ByteWriter& le(T v) { return write(v, false); }
  template <class T>
  ByteWriter& be(T v) { return write(v, true); }
  ByteWriter& bytes(std::span<const std::uint8_t> b) {
    buf_.insert(buf_.end(), b.begin(), b.end());
    return *this;
  }
  ByteWriter& zeros(std::size_t n) {
    buf_.insert(buf_.end(), n, 0);
    return *this;
  }
  /// The characters of s and a NUL.
  ByteWriter& cstring(std::string_view s) {
    buf_.insert(buf_.end(), s.begin(), s.end());
    buf_.push_back(0);
    return *this;
  }
  /// Overwrites sizeof(T) bytes at offset, e.g. a length field once the body is known.
  template <class T>
  void patch_le(std::size_t offset, T v) {
    ByteWriter tmp;
    tmp.le(v);
    std::memcpy(buf_.data() + offset, tmp.buf_.data(), sizeof(T));
  }

  std::size_t size() const { return buf_.size(); }
  const std::vector<std::uint8_t>& data() const { return buf_; }
  std::vector<std::uint8_t> take() { return std::move(buf_); }

 private:
  template <class T>
  ByteWriter& write(T v, bool big_endian) {
    static_assert(std::is_arithmetic_v<T>);
    const auto u = std::bit_cast<detail::Uint<T>>(v);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      const std::size_t shift = big_endian ? (sizeof(T) - 1 - i) : i;
      buf_.push_back(static_cast<std::uint8_t>(u >> (8 * shift)));
    }
    return *this;
  }
  std::vector<std::uint8_t> buf_;
};

}  // namespace pogo::proto
