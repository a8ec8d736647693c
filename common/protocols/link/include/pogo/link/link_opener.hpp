#pragma once
// Opens links by URI (uri.hpp) for a process that serves several vehicles: every radio:// link naming one dongle index
// shares that dongle (shared_radio.hpp), as a Crazyswarm lab runs up to 15 Crazyflies on one Crazyradio.

#include <functional>
#include <map>
#include <memory>
#include <string_view>

#include "pogo/link/crazyradio_link.hpp"
#include "pogo/link/link.hpp"
#include "pogo/link/shared_radio.hpp"
#include "pogo/link/usb_transport.hpp"

namespace pogo::link {

class LinkOpener {
 public:
  using UsbOpener = std::function<proto::Result<std::unique_ptr<UsbTransport>>(int device_index)>;
  explicit LinkOpener(UsbOpener usb = open_libusb_crazyradio, RadioTiming timing = {});

  proto::Result<std::unique_ptr<Link>> open(std::string_view uri);
  /// The dongle radio:// links with this device index were opened on; nullptr when none.
  std::shared_ptr<SharedRadio> radio(int device_index) const;

 private:
  UsbOpener usb_;
  RadioTiming timing_;
  std::map<int, std::shared_ptr<SharedRadio>> radios_;
};

}  // namespace pogo::link
