#include "pogo/link/crazyradio_link.hpp"
#include "pogo/link/link.hpp"
#include "pogo/link/udp_link.hpp"

namespace pogo::link {

proto::Result<std::unique_ptr<Link>> open_link(std::string_view text) {
  const auto uri = parse_uri(text);
  if (!uri) return uri.error();
  if (const auto* udp = std::get_if<UdpUri>(&*uri)) {
    auto l = UdpLink::open(*udp);
    if (!l) return l.error();
    return std::unique_ptr<Link>(std::move(*l));
  }
  const auto& radio = std::get<RadioUri>(*uri);
  auto usb = open_libusb_crazyradio(radio.device);
  if (!usb) return usb.error();
  auto l = CrazyradioLink::open(std::move(*usb), radio);
  if (!l) return l.error();
  return std::unique_ptr<Link>(std::move(*l));
}

}  // namespace pogo::link
