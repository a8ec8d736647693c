#include "pogo/link/link_opener.hpp"

#include "pogo/link/udp_link.hpp"

namespace pogo::link {

LinkOpener::LinkOpener(UsbOpener usb, RadioTiming timing) : usb_(std::move(usb)), timing_(timing) {}

proto::Result<std::unique_ptr<Link>> LinkOpener::open(std::string_view text) {
  const auto uri = parse_uri(text);
  if (!uri) return uri.error();
  if (const auto* udp = std::get_if<UdpUri>(&*uri)) {
    auto l = UdpLink::open(*udp);
    if (!l) return l.error();
    return std::unique_ptr<Link>(std::move(*l));
  }
  const auto& radio = std::get<RadioUri>(*uri);
  auto& shared = radios_[radio.device];
  if (!shared) {
    auto usb = usb_(radio.device);
    if (!usb) {
      radios_.erase(radio.device);
      return usb.error();
    }
    auto opened = SharedRadio::open(std::move(*usb), timing_.usb_timeout_ms);
    if (!opened) {
      radios_.erase(radio.device);
      return opened.error();
    }
    shared = std::move(*opened);
  }
  auto l = CrazyradioLink::open(shared, radio, timing_);
  if (!l) return l.error();
  return std::unique_ptr<Link>(std::move(*l));
}

std::shared_ptr<SharedRadio> LinkOpener::radio(int device_index) const {
  const auto it = radios_.find(device_index);
  return it == radios_.end() ? nullptr : it->second;
}

proto::Result<std::unique_ptr<Link>> open_link(std::string_view uri) { return LinkOpener().open(uri); }

}  // namespace pogo::link
