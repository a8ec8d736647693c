#pragma once
// The USB operations the Crazyradio link needs, behind an interface so that the protocol logic is
// tested against a fake dongle; LibusbTransport is the thin real layer.

#include <cstdint>
#include <memory>
#include <span>

#include "pogo/protocols/result.hpp"

namespace pogo::link {

inline constexpr std::uint16_t kCrazyradioVendor = 0x1915;
inline constexpr std::uint16_t kCrazyradioProduct = 0x7777;

/// Vendor control requests of the Crazyradio firmware.
enum class RadioRequest : std::uint8_t {
  kSetChannel = 0x01,
  kSetAddress = 0x02,
  kSetDataRate = 0x03,
  kSetPower = 0x04,
  kSetRetryDelay = 0x05,  ///< ARD
  kSetRetryCount = 0x06,  ///< ARC
  kAckEnable = 0x10,
};

class UsbTransport {
 public:
  virtual ~UsbTransport() = default;
  /// A vendor OUT control transfer (bmRequestType 0x40).
  virtual proto::Status control_out(RadioRequest request, std::uint16_t value, std::span<const std::uint8_t> data) = 0;
  /// Bulk OUT on endpoint 0x01.
  virtual proto::Status bulk_out(std::span<const std::uint8_t> data, int timeout_ms) = 0;
  /// Bulk IN on endpoint 0x81; returns the number of bytes read.
  virtual proto::Result<std::size_t> bulk_in(std::span<std::uint8_t> buf, int timeout_ms) = 0;
};

/// Opens the n-th attached Crazyradio through libusb-1.0.
proto::Result<std::unique_ptr<UsbTransport>> open_libusb_crazyradio(int device_index);

}  // namespace pogo::link
