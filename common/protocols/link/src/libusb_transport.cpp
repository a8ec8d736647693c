// The thin libusb-1.0 layer: every call maps to one libusb call; all protocol logic lives in
// CrazyradioLink, which is tested against a fake dongle.
#include <libusb.h>

#include <string>

#include "pogo/link/usb_transport.hpp"

namespace pogo::link {
namespace {

using proto::Errc;
using proto::make_error;

proto::Error usb_error(const std::string& what, int code) {
  return make_error(Errc::kIo, what + ": " + libusb_error_name(code));
}

class LibusbTransport final : public UsbTransport {
 public:
  LibusbTransport(libusb_context* ctx, libusb_device_handle* handle) : ctx_(ctx), handle_(handle) {}
  ~LibusbTransport() override {
    libusb_release_interface(handle_, 0);
    libusb_close(handle_);
    libusb_exit(ctx_);
  }
  LibusbTransport(const LibusbTransport&) = delete;
  LibusbTransport& operator=(const LibusbTransport&) = delete;

  proto::Status control_out(RadioRequest request, std::uint16_t value, std::span<const std::uint8_t> data) override {
    const int r = libusb_control_transfer(handle_, static_cast<std::uint8_t>(static_cast<unsigned>(LIBUSB_REQUEST_TYPE_VENDOR) | static_cast<unsigned>(LIBUSB_ENDPOINT_OUT)),
                                          static_cast<std::uint8_t>(request), value, 0,
                                          const_cast<unsigned char*>(data.data()), static_cast<std::uint16_t>(data.size()), 1000);
    if (r < 0) return usb_error("Crazyradio control request", r);
    return proto::ok_status();
  }

  proto::Status bulk_out(std::span<const std::uint8_t> data, int timeout_ms) override {
    int sent = 0;
    const int r = libusb_bulk_transfer(handle_, 0x01, const_cast<unsigned char*>(data.data()), static_cast<int>(data.size()),
                                       &sent, static_cast<unsigned>(timeout_ms));
    if (r < 0) return usb_error("Crazyradio bulk out", r);
    return proto::ok_status();
  }

  proto::Result<std::size_t> bulk_in(std::span<std::uint8_t> buf, int timeout_ms) override {
    int got = 0;
    const int r = libusb_bulk_transfer(handle_, 0x81, buf.data(), static_cast<int>(buf.size()), &got,
                                       static_cast<unsigned>(timeout_ms));
    if (r == LIBUSB_ERROR_TIMEOUT) return make_error(Errc::kTimeout, "Crazyradio did not answer");
    if (r < 0) return usb_error("Crazyradio bulk in", r);
    return static_cast<std::size_t>(got);
  }

 private:
  libusb_context* ctx_;
  libusb_device_handle* handle_;
};

}  // namespace

proto::Result<std::unique_ptr<UsbTransport>> open_libusb_crazyradio(int device_index) {
  libusb_context* ctx = nullptr;
  if (const int r = libusb_init(&ctx); r < 0) return usb_error("libusb_init", r);
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  libusb_device* found = nullptr;
  int seen = 0;
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) == 0 && d.idVendor == kCrazyradioVendor &&
        d.idProduct == kCrazyradioProduct && seen++ == device_index) {
      found = list[i];
      break;
    }
  }
  libusb_device_handle* handle = nullptr;
  const int opened = found != nullptr ? libusb_open(found, &handle) : LIBUSB_ERROR_NOT_FOUND;
  if (n >= 0) libusb_free_device_list(list, 1);
  if (found == nullptr) {
    libusb_exit(ctx);
    return make_error(Errc::kIo, "no Crazyradio number " + std::to_string(device_index) + " is attached (" +
                                     std::to_string(seen) + " found)");
  }
  if (opened < 0) {
    libusb_exit(ctx);
    return usb_error("opening the Crazyradio", opened);
  }
  libusb_set_configuration(handle, 1);
  if (const int r = libusb_claim_interface(handle, 0); r < 0) {
    libusb_close(handle);
    libusb_exit(ctx);
    return usb_error("claiming the Crazyradio interface", r);
  }
  return std::unique_ptr<UsbTransport>(new LibusbTransport(ctx, handle));
}

}  // namespace pogo::link
