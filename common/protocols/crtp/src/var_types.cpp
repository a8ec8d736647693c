#include "pogo/crtp/var_types.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "pogo/protocols/bytes.hpp"

namespace pogo::crtp {
namespace {

template <class T>
T read_le(std::span<const std::uint8_t> b) {
  proto::ByteReader r(b);
  T v{};
  r.le(v);
  return v;
}

template <class T>
std::vector<std::uint8_t> write_le(T v) {
  proto::ByteWriter w;
  w.le(v);
  return w.take();
}

template <class T>
double saturated(double v) {
  if (!std::isfinite(v)) return 0.0;
  return std::clamp(std::trunc(v), static_cast<double>(std::numeric_limits<T>::min()),
                    static_cast<double>(std::numeric_limits<T>::max()));
}

template <class T>
proto::Result<std::vector<std::uint8_t>> whole(double v, const std::string& name) {
  if (!std::isfinite(v) || v != std::floor(v) || v < static_cast<double>(std::numeric_limits<T>::min()) ||
      v > static_cast<double>(std::numeric_limits<T>::max())) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return proto::make_error(proto::Errc::kOutOfRange, name + " = " + buf + " is not a whole number in the range of its type");
  }
  return write_le(static_cast<T>(v));
}

}  // namespace

std::optional<VarType> log_var_type(std::uint8_t code) {
  if (code >= 1 && code <= 8) return static_cast<VarType>(code);
  return std::nullopt;
}

std::size_t var_size(VarType t) {
  switch (t) {
    case VarType::kUint8:
    case VarType::kInt8: return 1;
    case VarType::kUint16:
    case VarType::kInt16:
    case VarType::kFp16: return 2;
    case VarType::kUint32:
    case VarType::kInt32:
    case VarType::kFloat: return 4;
    case VarType::kUint64:
    case VarType::kInt64:
    case VarType::kDouble: return 8;
  }
  return 0;
}

const char* var_type_name(VarType t) {
  switch (t) {
    case VarType::kUint8: return "uint8_t";
    case VarType::kUint16: return "uint16_t";
    case VarType::kUint32: return "uint32_t";
    case VarType::kInt8: return "int8_t";
    case VarType::kInt16: return "int16_t";
    case VarType::kInt32: return "int32_t";
    case VarType::kFloat: return "float";
    case VarType::kFp16: return "FP16";
    case VarType::kUint64: return "uint64_t";
    case VarType::kInt64: return "int64_t";
    case VarType::kDouble: return "double";
  }
  return "?";
}

std::optional<VarType> var_type_of_name(std::string_view name) {
  for (std::uint8_t code = static_cast<std::uint8_t>(VarType::kUint8); code <= static_cast<std::uint8_t>(VarType::kDouble); ++code) {
    const auto t = static_cast<VarType>(code);
    if (name == var_type_name(t)) return t;
  }
  return std::nullopt;
}

float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = (h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1Fu;
  const std::uint32_t fraction = h & 0x3FFu;
  if (exponent == 0) {
    // Zero or subnormal: fraction * 2^-24, exact in a float.
    const float magnitude = std::ldexp(static_cast<float>(fraction), -24);
    return sign != 0 ? -magnitude : magnitude;
  }
  if (exponent == 0x1F) return std::bit_cast<float>(sign | 0x7F800000u | (fraction << 13));
  return std::bit_cast<float>(sign | ((exponent + 112u) << 23) | (fraction << 13));
}

std::uint16_t float_to_half(float f) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  const std::uint16_t sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
  const std::uint32_t abs = bits & 0x7FFFFFFFu;
  if (abs > 0x7F800000u) return static_cast<std::uint16_t>(sign | 0x7E00u | ((abs >> 13) & 0x3FFu));  // NaN, quiet
  if (abs >= 0x477FF000u) return static_cast<std::uint16_t>(sign | 0x7C00u);  // rounds past 65504: infinity
  if (abs < 0x38800000u) {
    // Below the smallest normal half (2^-14): a subnormal, fraction = round(|f| * 2^24) to nearest even.
    const float scaled = std::ldexp(std::bit_cast<float>(abs), 24);
    const float rounded = std::nearbyint(scaled);  // the default rounding mode is to nearest even
    return static_cast<std::uint16_t>(sign | static_cast<std::uint16_t>(rounded));
  }
  // Normal: drop 13 fraction bits with round to nearest even; a carry into the exponent is correct as it is.
  const std::uint32_t rebased = abs - (112u << 23);
  const std::uint32_t half = rebased >> 13;
  const std::uint32_t rest = rebased & 0x1FFFu;
  const std::uint32_t round_up = rest > 0x1000u || (rest == 0x1000u && (half & 1u) != 0) ? 1u : 0u;
  return static_cast<std::uint16_t>(sign | (half + round_up));
}

proto::Result<double> decode_var(VarType t, std::span<const std::uint8_t> b) {
  if (b.size() != var_size(t)) {
    return proto::make_error(proto::Errc::kTruncated, std::string(var_type_name(t)) + " needs " + std::to_string(var_size(t)) +
                                                          " bytes, got " + std::to_string(b.size()));
  }
  switch (t) {
    case VarType::kUint8: return static_cast<double>(b[0]);
    case VarType::kInt8: return static_cast<double>(static_cast<std::int8_t>(b[0]));
    case VarType::kUint16: return static_cast<double>(read_le<std::uint16_t>(b));
    case VarType::kInt16: return static_cast<double>(read_le<std::int16_t>(b));
    case VarType::kUint32: return static_cast<double>(read_le<std::uint32_t>(b));
    case VarType::kInt32: return static_cast<double>(read_le<std::int32_t>(b));
    case VarType::kUint64: return static_cast<double>(read_le<std::uint64_t>(b));
    case VarType::kInt64: return static_cast<double>(read_le<std::int64_t>(b));
    case VarType::kFloat: return static_cast<double>(read_le<float>(b));
    case VarType::kDouble: return read_le<double>(b);
    case VarType::kFp16: return static_cast<double>(half_to_float(read_le<std::uint16_t>(b)));
  }
  return proto::make_error(proto::Errc::kUnknownType, "no such variable type");
}

double fetched_as(VarType t, double v) {
  switch (t) {
    case VarType::kUint8: return saturated<std::uint8_t>(v);
    case VarType::kInt8: return saturated<std::int8_t>(v);
    case VarType::kUint16: return saturated<std::uint16_t>(v);
    case VarType::kInt16: return saturated<std::int16_t>(v);
    case VarType::kUint32: return saturated<std::uint32_t>(v);
    case VarType::kInt32: return saturated<std::int32_t>(v);
    case VarType::kUint64: return saturated<std::uint64_t>(v);
    case VarType::kInt64: return saturated<std::int64_t>(v);
    case VarType::kFp16: return std::isfinite(v) ? std::clamp(v, -65504.0, 65504.0) : v;
    case VarType::kFloat:
    case VarType::kDouble: return v;
  }
  return v;
}

proto::Result<std::vector<std::uint8_t>> encode_var(VarType t, double v, const std::string& name) {
  switch (t) {
    case VarType::kUint8: return whole<std::uint8_t>(v, name);
    case VarType::kInt8: return whole<std::int8_t>(v, name);
    case VarType::kUint16: return whole<std::uint16_t>(v, name);
    case VarType::kInt16: return whole<std::int16_t>(v, name);
    case VarType::kUint32: return whole<std::uint32_t>(v, name);
    case VarType::kInt32: return whole<std::int32_t>(v, name);
    case VarType::kUint64: return whole<std::uint64_t>(v, name);
    case VarType::kInt64: return whole<std::int64_t>(v, name);
    default: break;
  }
  const double limit = t == VarType::kFp16 ? 65504.0 : t == VarType::kFloat ? std::numeric_limits<float>::max()
                                                                            : std::numeric_limits<double>::max();
  if (!std::isfinite(v) || std::abs(v) > limit) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return proto::make_error(std::isfinite(v) ? proto::Errc::kOutOfRange : proto::Errc::kNonFinite,
                             name + " = " + buf + " does not fit a " + var_type_name(t));
  }
  if (t == VarType::kFloat) return write_le(static_cast<float>(v));
  if (t == VarType::kDouble) return write_le(v);
  return write_le(float_to_half(static_cast<float>(v)));
}

}  // namespace pogo::crtp
