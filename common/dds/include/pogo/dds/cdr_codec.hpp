#pragma once
// Typed samples to and from the serialized CDR bytes DDS puts on the wire (4-byte encapsulation
// header included), which is what recordings hold (MCAP "cdr" encoding). Decoding is total: bytes
// that are not a valid sample of the type give nullopt, never a crash.

#include <algorithm>
#include <cstdint>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace pogo::dds {

template <class PubSubType>
std::vector<std::uint8_t> encode_cdr(const typename PubSubType::type& sample) {
  PubSubType type;
  auto sample_copy = sample;  // serialize() takes a non-const pointer
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample_copy)());
  if (!type.serialize(&sample_copy, &payload)) return {};
  return {payload.data, payload.data + payload.length};
}

template <class PubSubType>
std::optional<typename PubSubType::type> decode_cdr(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 4 || bytes.size() > UINT32_MAX) return std::nullopt;
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  typename PubSubType::type sample;
  try {
    // fastcdr throws NotEnoughMemoryException on truncated input; the generated deserialize lets it out.
    if (!type.deserialize(&payload, &sample)) return std::nullopt;
  } catch (...) {
    return std::nullopt;
  }
  return sample;
}

/// The plain sample of CDR bytes: decode_cdr, then from_msg (pogo/msg/convert.hpp, which the caller includes; found by
/// argument-dependent lookup). nullopt for bytes that are no sample of the type, or a sample from_msg refuses
/// (non-finite, a quaternion off unit norm, an enum out of range).
template <class PubSubType>
auto decode_plain(std::span<const std::uint8_t> bytes) -> decltype(from_msg(std::declval<const typename PubSubType::type&>())) {
  const auto wire = decode_cdr<PubSubType>(bytes);
  if (!wire) return std::nullopt;
  return from_msg(*wire);
}

}  // namespace pogo::dds
