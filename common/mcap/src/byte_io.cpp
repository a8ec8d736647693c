#include "byte_io.hpp"

namespace pogo::mcap::detail {

void ByteWriter::string_map(const std::map<std::string, std::string>& m) {
  const std::size_t at = begin_length32();
  for (const auto& [k, v] : m) {
    string(k);
    string(v);
  }
  finish_length32(at);
}

void ByteWriter::u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m) {
  u32(static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    u16(k);
    u64(v);
  }
}

void ByteWriter::finish_length32(std::size_t at) {
  const auto n = static_cast<std::uint32_t>(out_.size() - at - 4);
  for (int i = 0; i < 4; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(n >> (8 * i));
}

std::uint64_t ByteReader::le(int n) {
  if (!ok_ || in_.size() - pos_ < static_cast<std::size_t>(n)) {
    ok_ = false;
    return 0;
  }
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | in_[pos_ + static_cast<std::size_t>(i)];
  pos_ += static_cast<std::size_t>(n);
  return v;
}

std::span<const std::uint8_t> ByteReader::bytes(std::uint64_t n) {
  if (!ok_ || in_.size() - pos_ < n) {
    ok_ = false;
    return {};
  }
  auto out = in_.subspan(pos_, static_cast<std::size_t>(n));
  pos_ += static_cast<std::size_t>(n);
  return out;
}

std::string ByteReader::string() {
  const auto b = bytes32();
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

std::map<std::string, std::string> ByteReader::string_map() {
  std::map<std::string, std::string> m;
  ByteReader inner(bytes32());
  if (!ok_) return m;
  while (inner.remaining() > 0) {
    std::string k = inner.string();
    std::string v = inner.string();
    if (!inner.ok()) {
      ok_ = false;
      return {};
    }
    m.insert_or_assign(std::move(k), std::move(v));
  }
  return m;
}

std::map<std::uint16_t, std::uint64_t> ByteReader::u16_u64_map() {
  std::map<std::uint16_t, std::uint64_t> m;
  ByteReader inner(bytes32());
  if (!ok_) return m;
  while (inner.remaining() > 0) {
    const std::uint16_t k = inner.u16();
    const std::uint64_t v = inner.u64();
    if (!inner.ok()) {
      ok_ = false;
      return {};
    }
    m.insert_or_assign(k, v);
  }
  return m;
}

}  // namespace pogo::mcap::detail
