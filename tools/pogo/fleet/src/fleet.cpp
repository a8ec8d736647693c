#include "pogo/fleet/fleet.hpp"

#include <charconv>
#include <limits>

#include "pogo/link/uri.hpp"
#include "pogo/protocols/sockets.hpp"

namespace pogo::fleet {
namespace {

using config::Section;

constexpr std::uint64_t kAddressMask = (1ULL << 40) - 1;  // a Crazyradio address has 40 bits

std::string name_for(const std::string& pattern, int id) {
  std::string out = pattern;
  for (auto at = out.find("{id}"); at != std::string::npos; at = out.find("{id}", at)) out.replace(at, 4, std::to_string(id));
  return out;
}

// Names go into launch-file commands and NatNet descriptions: plain characters only, so no quoting can go wrong.
bool plain_name(const std::string& s) {
  if (s.empty() || s.size() > 255) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::uint64_t radio_address(Section& s, std::string_view key) {
  const std::string text = s.word(key);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 16);
  if (text.size() != 10 || ec != std::errc() || end != text.data() + text.size()) {
    s.fail(key, "must be 10 hexadecimal digits (a 40-bit radio address), got '" + text + "'");
  }
  return v;
}

}  // namespace

Fleet load_fleet(const config::ParamFile& file) {
  Section root = file.root();
  Fleet f;
  f.name = root.word("fleet");
  if (!plain_name(f.name)) root.fail("fleet", "must be letters, digits, '_', '-' or '.', got '" + f.name + "'");

  Section vehicles = root.section("vehicles");
  const int count = vehicles.integer_in_range("count", 1, std::numeric_limits<std::uint16_t>::max());
  const int first_id = vehicles.integer_in_range("first_id", 1, std::numeric_limits<std::uint16_t>::max());
  if (first_id + count - 1 > std::numeric_limits<std::uint16_t>::max()) {
    vehicles.fail("count", "ids " + std::to_string(first_id) + " .. " + std::to_string(first_id + count - 1) + " go beyond 65535");
  }
  const std::string pattern = vehicles.word("rigid_body_name");
  if (pattern.find("{id}") == std::string::npos) vehicles.fail("rigid_body_name", "must contain {id}: each vehicle's name is its own");
  vehicles.finish();

  Section layout = root.section("layout");
  const int columns = layout.integer_in_range("columns", 1, 1000);
  const double spacing_m = layout.in_range("spacing_m", 0.2, 10.0);
  const Eigen::Vector3d first = layout.vec3("origin_m");
  if (first.z() < 0.02 || first.z() > 1.0) layout.fail("origin_m", "its z, the starting height, must be in [0.02, 1] m");
  const Eigen::Vector2d origin = first.head<2>();
  f.start_z_m = first.z();
  const Eigen::Vector2d stand_offset = layout.vec2("stand_offset_m");
  if (!stand_offset.allFinite() || stand_offset.norm() < 0.15 || stand_offset.norm() > 10.0) {
    layout.fail("stand_offset_m", "must be 0.15 .. 10 m from the spot (a bounce above the stand would hit it)");
  }
  layout.finish();

  Section arena = root.section("arena");
  const double margin_m = arena.in_range("margin_m", 0.0, 10.0);
  const double max_height_m = arena.in_range("max_height_m", 0.1, 10.0);
  arena.finish();

  Section radio = root.section("radio");
  f.link = radio.choice("link", {"emulated", "crazyradio"}) == "crazyradio" ? LinkKind::kCrazyradio : LinkKind::kEmulated;
  const std::uint64_t address_base = radio_address(radio, "address_base");
  const int channel = radio.integer_in_range("channel", 0, 125);
  const std::string rate_name = radio.choice("rate", {"250K", "1M", "2M"});
  const link::DataRate rate = rate_name == "250K" ? link::DataRate::k250K : rate_name == "1M" ? link::DataRate::k1M : link::DataRate::k2M;
  const int first_device = radio.integer_in_range("first_device", 0, 255);
  // Bitcraze: Crazyswarm "has been shown to handle at least 15 Crazyflies per radio" (crazyflie-firmware issue 434).
  const int per_radio = radio.integer_in_range("vehicles_per_radio", 1, 15);
  f.emulators = radio.integer_in_range("emulators", 1, kMaxEmulators);
  if (f.link == LinkKind::kCrazyradio && f.emulators != 1) radio.fail("emulators", "must be 1 for crazyradio links (there is no emulator)");
  if (f.emulators > count) radio.fail("emulators", "more emulators than vehicles (" + std::to_string(count) + ")");
  f.pose_broadcast = f.link == LinkKind::kCrazyradio && per_radio > 1;
  if (f.pose_broadcast && count > 256) {
    radio.fail("vehicles_per_radio", "with shared radios the poses are broadcast under the last byte of each address, and " +
                                         std::to_string(count) + " consecutive addresses on one channel repeat it: at most 256");
  }
  if (f.link == LinkKind::kCrazyradio && address_base + static_cast<std::uint64_t>(count) - 1 > kAddressMask) {
    radio.fail("address_base", "the addresses of " + std::to_string(count) + " vehicles go beyond 40 bits");
  }
  radio.finish();

  Section mocap = root.section("mocap");
  f.mocap_server_address = mocap.word("server_address");
  if (!proto::parse_ipv4(f.mocap_server_address)) {
    mocap.fail("server_address", "must be an IPv4 address such as 192.168.1.100, got '" + f.mocap_server_address + "'");
  }
  mocap.finish();
  root.finish();

  if (f.link == LinkKind::kEmulated && count > kMaxEmulatedVehicles) {
    throw config::ParamError(file.name() + ": key 'vehicles.count': an emulated fleet has at most " + std::to_string(kMaxEmulatedVehicles) +
                             " vehicles (the CRTP ports of one graph; the next domain's start 128 above), got " + std::to_string(count) +
                             ": spread a larger fleet over hosts or graphs");
  }
  for (int i = 0; i < count; ++i) {
    FleetVehicle v;
    v.id = first_id + i;
    v.rigid_body_name = name_for(pattern, v.id);
    if (!plain_name(v.rigid_body_name)) {
      throw config::ParamError(file.name() + ": key 'vehicles.rigid_body_name': '" + v.rigid_body_name +
                               "' must be letters, digits, '_', '-' or '.' (at most 255)");
    }
    v.spot_m = origin + spacing_m * Eigen::Vector2d(i % columns, i / columns);
    v.stand_m = v.spot_m + stand_offset;
    v.emulator = static_cast<int>(static_cast<long>(i) * f.emulators / count);  // consecutive groups, sizes within one
    if (f.link == LinkKind::kCrazyradio) {
      link::RadioUri uri;
      uri.device = first_device + i / per_radio;
      uri.channel = channel;
      uri.rate = rate;
      uri.address = address_base + static_cast<std::uint64_t>(i);
      v.radio_uri = link::to_string(link::Uri{uri});
    }
    f.vehicles.push_back(std::move(v));
  }
  Eigen::Vector2d lo = f.vehicles.front().spot_m, hi = lo;
  for (const auto& v : f.vehicles) {
    lo = lo.cwiseMin(v.spot_m).cwiseMin(v.stand_m);
    hi = hi.cwiseMax(v.spot_m).cwiseMax(v.stand_m);
  }
  f.arena_min_m = Eigen::Vector3d(lo.x() - margin_m, lo.y() - margin_m, 0.05);
  f.arena_max_m = Eigen::Vector3d(hi.x() + margin_m, hi.y() + margin_m, max_height_m);
  return f;
}

}  // namespace pogo::fleet
