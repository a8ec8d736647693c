#pragma once
// The error value every decoder and link returns instead of throwing: decoders are total.

#include <string>
#include <utility>
#include <variant>

namespace pogo::proto {

enum class Errc {
  kTruncated,    ///< the input ends before the message does
  kOversized,    ///< a length or count exceeds what the format or our limits allow
  kBadVersion,   ///< a protocol version we do not speak
  kBadValue,     ///< a field holds a value the format forbids
  kUnknownType,  ///< a message or packet type we do not know
  kOutOfRange,   ///< an encoder input outside the field's range
  kNonFinite,    ///< an encoder input that is NaN or infinite
  kIo,           ///< the operating system refused (socket, USB)
  kTimeout,      ///< nothing arrived in time
  kClosed,       ///< the peer closed the connection
  kLinkLost,     ///< too many packets went unacknowledged
};

const char* errc_name(Errc e);

struct Error {
  Errc code;
  std::string message;
};

inline Error make_error(Errc code, std::string message) { return Error{code, std::move(message)}; }

/// A value or an Error. Accessing the wrong alternative is a programming error (std::bad_variant_access).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}   // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return std::get<0>(v_); }
  T& value() & { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

struct Unit {};
using Status = Result<Unit>;
inline Status ok_status() { return Unit{}; }

}  // namespace pogo::proto
