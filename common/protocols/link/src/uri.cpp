#include "pogo/link/uri.hpp"

#include <charconv>
#include <cstdio>
#include <vector>

#include "pogo/protocols/sockets.hpp"

namespace pogo::link {
namespace {

using proto::Errc;
using proto::make_error;

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = s.find(sep, start);
    parts.push_back(s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) break;
    start = at + 1;
  }
  return parts;
}

template <class T>
bool number(std::string_view s, T& out, int base = 10) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out, base);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

proto::Result<Uri> parse_udp(std::string_view rest, std::string_view text) {
  const auto colon = rest.rfind(':');
  if (colon == std::string_view::npos) return make_error(Errc::kBadValue, "'" + std::string(text) + "': expected udp://HOST:PORT");
  UdpUri u;
  u.host = std::string(rest.substr(0, colon));
  unsigned port = 0;
  if (!number(rest.substr(colon + 1), port) || port == 0 || port > 65535) {
    return make_error(Errc::kOutOfRange, "'" + std::string(text) + "': port must be 1..65535");
  }
  u.port = static_cast<std::uint16_t>(port);
  if (!proto::parse_ipv4(u.host)) {
    return make_error(Errc::kBadValue, "'" + std::string(text) + "': host must be an IPv4 address or localhost");
  }
  return Uri{u};
}

proto::Result<Uri> parse_radio(std::string_view rest, std::string_view text) {
  const std::string t(text);
  std::string_view path = rest;
  std::string_view query;
  if (const auto q = rest.find('?'); q != std::string_view::npos) {
    path = rest.substr(0, q);
    query = rest.substr(q + 1);
  }
  const auto parts = split(path, '/');
  if (parts.size() < 3 || parts.size() > 4) {
    return make_error(Errc::kBadValue, "'" + t + "': expected radio://DEVICE/CHANNEL/RATE[/ADDRESS]");
  }
  RadioUri r;
  if (!number(parts[0], r.device) || r.device < 0) return make_error(Errc::kBadValue, "'" + t + "': bad device index");
  if (!number(parts[1], r.channel) || r.channel < 0 || r.channel > 125) {
    return make_error(Errc::kOutOfRange, "'" + t + "': channel must be 0..125");
  }
  if (parts[2] == "250K") {
    r.rate = DataRate::k250K;
  } else if (parts[2] == "1M") {
    r.rate = DataRate::k1M;
  } else if (parts[2] == "2M") {
    r.rate = DataRate::k2M;
  } else {
    return make_error(Errc::kBadValue, "'" + t + "': rate must be 250K, 1M or 2M");
  }
  if (parts.size() == 4) {
    const std::string_view a = parts[3];
    if (a.size() != 10 || !number(a, r.address, 16)) {
      return make_error(Errc::kBadValue, "'" + t + "': address must be 10 hex digits");
    }
  }
  for (std::string_view kv : query.empty() ? std::vector<std::string_view>{} : split(query, '&')) {
    if (kv == "safelink=1") {
      r.safelink = true;
    } else if (kv == "safelink=0") {
      r.safelink = false;
    } else {
      return make_error(Errc::kBadValue, "'" + t + "': unknown option '" + std::string(kv) + "'");
    }
  }
  return Uri{r};
}

}  // namespace

proto::Result<Uri> parse_uri(std::string_view text) {
  const auto sep = text.find("://");
  if (sep == std::string_view::npos) return make_error(Errc::kBadValue, "'" + std::string(text) + "' is not a link URI");
  const std::string_view scheme = text.substr(0, sep);
  const std::string_view rest = text.substr(sep + 3);
  if (scheme == "udp") return parse_udp(rest, text);
  if (scheme == "radio") return parse_radio(rest, text);
  return make_error(Errc::kBadValue, "unknown link scheme '" + std::string(scheme) + "' (udp or radio)");
}

std::string to_string(const Uri& uri) {
  if (const auto* u = std::get_if<UdpUri>(&uri)) return "udp://" + u->host + ":" + std::to_string(u->port);
  const auto& r = std::get<RadioUri>(uri);
  static const char* kRates[] = {"250K", "1M", "2M"};
  char address[16];
  std::snprintf(address, sizeof(address), "%010llX", static_cast<unsigned long long>(r.address));
  return "radio://" + std::to_string(r.device) + "/" + std::to_string(r.channel) + "/" +
         kRates[static_cast<int>(r.rate)] + "/" + address + (r.safelink ? "" : "?safelink=0");
}

}  // namespace pogo::link
