#pragma once
// Hand-written wire images from the documented layouts, built field by field with the core's byte
// writer so they do not depend on this module's encoders. Byte counts and sizes of bitstream 4.1 are
// written as literals worked out by hand next to each builder.

#include <cstdint>
#include <string_view>

#include "pogo/natnet/message.hpp"
#include "pogo/natnet/version.hpp"
#include "pogo/protocols/bytes.hpp"

namespace pogo::natnet::test {

class Golden {
 public:
  Golden& i16(std::int16_t v) { return put(v); }
  Golden& u16(std::uint16_t v) { return put(v); }
  Golden& i32(std::int32_t v) { return put(v); }
  Golden& u32(std::uint32_t v) { return put(v); }
  Golden& u64(std::uint64_t v) { return put(v); }
  Golden& f32(float v) { return put(v); }
  Golden& f64(double v) { return put(v); }
  Golden& u8(std::uint8_t v) { return put(v); }
  Golden& floats(std::initializer_list<float> vs) {
    for (float v : vs) f32(v);
    return *this;
  }
  /// Characters and their NUL.
  Golden& str(std::string_view s) {
    // One byte at a time: GCC 12 warns falsely (-Wstringop-overflow) about vector range inserts here.
    for (char c : s) u8(static_cast<std::uint8_t>(c));
    return u8(0);
  }
  Golden& zeros(std::size_t n) {
    w_.zeros(n);
    return *this;
  }
  Golden& raw(std::initializer_list<std::uint8_t> bytes) {
    for (auto b : bytes) u8(b);
    return *this;
  }
  std::size_t size() const { return w_.size(); }
  const Bytes& payload() const { return w_.data(); }
  /// The payload behind a header whose length is the payload's.
  Bytes message(MessageId id) const;

 private:
  template <class T>
  Golden& put(T v) {
    w_.le(v);
    return *this;
  }
  proto::ByteWriter w_;
};

/// A frame holding one of every list (skipped ones included) and two rigid bodies; see golden.cpp.
Bytes golden_full_frame(Bitstream v);
inline constexpr std::size_t kFullFramePayloadBytes3x = 339;  // 3.0, 3.1, 4.0
inline constexpr std::size_t kFullFramePayloadBytes41 = 459;
/// A frame with the two rigid bodies and every other list empty: what the encoder must produce.
Bytes golden_rigid_body_frame(Bitstream v);
/// A MODELDEF with one description of every type (and, in 4.1, one of an unknown type).
Bytes golden_model_def(Bitstream v);
Bytes golden_server_info();
Bytes golden_connect();

}  // namespace pogo::natnet::test
