#pragma once
// Helpers shared by the CRTP tests: golden vectors are whole wire packets (header byte first).

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "pogo/crtp/codec.hpp"

namespace pogo::crtp::test {

using Bytes = std::vector<std::uint8_t>;

inline Packet packet_of(const Bytes& wire) {
  auto p = parse(wire);
  EXPECT_TRUE(p.ok());
  return p.ok() ? *p : Packet{};
}

/// Encodes and serialises; an empty vector when encoding fails (the test then shows the error).
template <class T>
Bytes wire_of(const T& message) {
  auto p = encode(message);
  EXPECT_TRUE(p.ok()) << p.error().message;
  if (!p.ok()) return {};
  auto bytes = serialize(*p);
  EXPECT_TRUE(bytes.ok());
  return bytes.ok() ? *bytes : Bytes{};
}

template <class T>
proto::Errc encode_error(const T& message) {
  auto p = encode(message);
  EXPECT_FALSE(p.ok()) << "encoding unexpectedly succeeded";
  return p.ok() ? proto::Errc::kIo : p.error().code;
}

template <class T>
proto::Errc decode_error(const Bytes& wire) {
  auto m = decode<T>(packet_of(wire));
  EXPECT_FALSE(m.ok()) << "decoding unexpectedly succeeded";
  return m.ok() ? proto::Errc::kIo : m.error().code;
}

template <class T>
T round_trip(const T& message) {
  auto p = encode(message);
  EXPECT_TRUE(p.ok()) << p.error().message;
  if (!p.ok()) return T{};
  auto m = decode<T>(*p);
  EXPECT_TRUE(m.ok()) << m.error().message;
  return m.ok() ? *m : T{};
}

}  // namespace pogo::crtp::test
