#include "pogo/crtp/config_block.hpp"

#include <cmath>
#include <string>

#include "pogo/protocols/bytes.hpp"

namespace pogo::crtp {
namespace {

constexpr std::uint8_t kMaxChannel = 125;
constexpr std::uint8_t kMaxDataRate = 2;
constexpr std::uint64_t kMaxAddress = (std::uint64_t{1} << 40) - 1;

std::uint8_t checksum(std::span<const std::uint8_t> bytes) {
  unsigned sum = 0;
  for (const auto b : bytes) sum += b;
  return static_cast<std::uint8_t>(sum & 0xFF);
}

}  // namespace

proto::Result<std::vector<std::uint8_t>> encode_config_block(const ConfigBlock& b) {
  if (b.version > 1) return proto::make_error(proto::Errc::kBadVersion, "config block version " + std::to_string(b.version) + ", not 0 or 1");
  if (b.radio_channel > kMaxChannel) {
    return proto::make_error(proto::Errc::kOutOfRange, "radio channel " + std::to_string(b.radio_channel) + " is above 125");
  }
  if (b.radio_data_rate > kMaxDataRate) {
    return proto::make_error(proto::Errc::kOutOfRange, "data rate " + std::to_string(b.radio_data_rate) + " is not 0, 1 or 2");
  }
  if (!std::isfinite(b.pitch_trim) || !std::isfinite(b.roll_trim)) return proto::make_error(proto::Errc::kNonFinite, "a trim is not finite");
  if (b.radio_address > kMaxAddress) return proto::make_error(proto::Errc::kOutOfRange, "radio address beyond 40 bits");
  proto::ByteWriter w;
  w.le(kConfigBlockMagic).le(b.version).le(b.radio_channel).le(b.radio_data_rate).le(b.pitch_trim).le(b.roll_trim);
  if (b.version == 1) {
    w.le(static_cast<std::uint8_t>(b.radio_address >> 32)).le(static_cast<std::uint32_t>(b.radio_address & 0xFFFFFFFFu));
  }
  w.le(checksum(w.data()));
  return w.take();
}

proto::Result<ConfigBlock> decode_config_block(std::span<const std::uint8_t> eeprom) {
  proto::ByteReader r(eeprom);
  std::uint32_t magic = 0;
  ConfigBlock b;
  if (!r.le(magic) || !r.le(b.version)) return proto::make_error(proto::Errc::kTruncated, "config block: fewer than 5 bytes");
  if (magic != kConfigBlockMagic) return proto::make_error(proto::Errc::kBadValue, "config block: no magic \"0xBC\" (blank or foreign EEPROM)");
  if (b.version > 1) return proto::make_error(proto::Errc::kBadVersion, "config block version " + std::to_string(b.version) + ", not 0 or 1");
  const std::size_t size = b.version == 0 ? kConfigBlockV0Bytes : kConfigBlockV1Bytes;
  if (eeprom.size() < size) {
    return proto::make_error(proto::Errc::kTruncated, "config block version " + std::to_string(b.version) + ": " +
                                                          std::to_string(eeprom.size()) + " bytes, needs " + std::to_string(size));
  }
  r.le(b.radio_channel);
  r.le(b.radio_data_rate);
  r.le(b.pitch_trim);
  r.le(b.roll_trim);
  if (b.version == 1) {
    std::uint8_t high = 0;
    std::uint32_t low = 0;
    r.le(high);
    r.le(low);
    b.radio_address = (static_cast<std::uint64_t>(high) << 32) | low;
  }
  std::uint8_t sum = 0;
  r.le(sum);
  if (!r.ok()) return proto::make_error(proto::Errc::kTruncated, "config block ends early");
  if (sum != checksum(eeprom.first(size - 1))) return proto::make_error(proto::Errc::kBadValue, "config block: checksum does not match");
  if (b.radio_channel > kMaxChannel || b.radio_data_rate > kMaxDataRate || !std::isfinite(b.pitch_trim) || !std::isfinite(b.roll_trim)) {
    return proto::make_error(proto::Errc::kBadValue, "config block: a field out of its range (channel " + std::to_string(b.radio_channel) +
                                                         ", data rate " + std::to_string(b.radio_data_rate) + ")");
  }
  return b;
}

}  // namespace pogo::crtp
