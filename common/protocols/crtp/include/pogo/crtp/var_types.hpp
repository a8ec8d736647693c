#pragma once
// The value types of the Crazyflie's log and param variables on the wire. A log variable's type is one of the
// codes below; a param's type is a bit field (param.hpp) that maps to the same kinds. Values travel
// little-endian; fp16 is IEEE 754 binary16 (1 sign, 5 exponent, 10 fraction bits).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::crtp {

enum class VarType : std::uint8_t {
  kUint8 = 1,
  kUint16 = 2,
  kUint32 = 3,
  kInt8 = 4,
  kInt16 = 5,
  kInt32 = 6,
  kFloat = 7,
  kFp16 = 8,
  kUint64 = 9,   ///< params only (the param type field can say 8 bytes); no log code
  kInt64 = 10,   ///< params only
  kDouble = 11,  ///< params only
};

/// The log type code's VarType; nothing for a code the log protocol does not define (0, 9..15).
std::optional<VarType> log_var_type(std::uint8_t code);
std::size_t var_size(VarType t);
const char* var_type_name(VarType t);  ///< as cflib names them: uint8_t, ..., float, FP16
/// The type var_type_name() names; nothing for another name.
std::optional<VarType> var_type_of_name(std::string_view name);

/// IEEE binary16 to float, exact for every input (subnormals, infinities, NaN).
float half_to_float(std::uint16_t h);
/// float to IEEE binary16, rounding to nearest even; beyond the largest half (65504) it gives infinity, NaN stays NaN.
std::uint16_t float_to_half(float f);

/// A value read off the wire, as a double (every integer type up to 32 bits and both floats are exact in one;
/// 64-bit integers beyond 2^53 round).
proto::Result<double> decode_var(VarType t, std::span<const std::uint8_t> bytes);

/// A value as the firmware's fetch into type t makes it: integers truncated toward zero and, where the firmware's
/// cast would wrap, saturated at the type's range (non-finite: 0); fp16 saturated at +-65504 as its conversion is;
/// float and double unchanged. What encode_var() then takes without an error (but a non-finite float).
double fetched_as(VarType t, double value);

/// A value for the wire. Integers must be whole and within the type's range, floats finite (fp16: within
/// +-65504): otherwise an error naming `name`, never a wrapped or clamped value.
proto::Result<std::vector<std::uint8_t>> encode_var(VarType t, double value, const std::string& name);

}  // namespace pogo::crtp
