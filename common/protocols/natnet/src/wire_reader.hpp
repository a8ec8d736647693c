#pragma once
// A little-endian reader over one payload that keeps the first failure and its reason, so a decoder
// reads a run of fields and reports the field that broke. After a failure every read returns zero
// and consumes nothing.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "pogo/natnet/geometry.hpp"
#include "pogo/protocols/bytes.hpp"
#include "pogo/protocols/result.hpp"

namespace pogo::natnet::detail {

class WireReader {
 public:
  explicit WireReader(std::span<const std::uint8_t> bytes) : reader_(bytes) {}

  template <class T>
  T read(const char* field) {
    T value{};
    if (failed()) return value;
    if (!reader_.le(value)) truncated(field);
    return value;
  }
  Vec3 vec3(const char* field);
  Quat quat(const char* field);
  /// A NUL-terminated string of at most max_len characters.
  std::string cstring(const char* field, std::size_t max_len);
  /// A char[size] field holding a NUL-terminated string.
  std::string fixed_string(const char* field, std::size_t size);
  /// An int32 list count: not negative, at most max_count, and count * min_item_bytes must fit in what
  /// is left, so nothing is reserved or looped over for bytes that are not there.
  std::size_t count(const char* field, std::size_t max_count, std::size_t min_item_bytes);
  void skip(std::size_t bytes, const char* field);
  /// Fails (kOversized) unless every byte has been read.
  void expect_end(const char* what);

  void fail(proto::Errc code, std::string message);
  bool failed() const { return error_.has_value(); }
  std::size_t offset() const { return reader_.offset(); }
  std::size_t remaining() const { return reader_.remaining(); }

  template <class T>
  proto::Result<T> finish(T value) const {
    if (error_) return *error_;
    return value;
  }

 private:
  void truncated(const char* field);

  proto::ByteReader reader_;
  std::optional<proto::Error> error_;
};

}  // namespace pogo::natnet::detail
