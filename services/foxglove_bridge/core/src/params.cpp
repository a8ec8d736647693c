#include "pogo/foxglove_bridge/params.hpp"

#include <arpa/inet.h>

#include <algorithm>

namespace pogo::foxglove_bridge {

BridgeParams load_bridge_params(config::Section root, const std::vector<std::string>& known_topics) {
  BridgeParams p;
  config::Section server = root.section("server");
  p.address = server.word("address");
  in_addr parsed{};
  if (inet_pton(AF_INET, p.address.c_str(), &parsed) != 1) server.fail("address", "must be an IPv4 address, got '" + p.address + "'");
  p.port = static_cast<std::uint16_t>(server.integer_in_range("port", 1, 65535));
  p.hub.name = server.word("name");
  server.finish();
  config::Section clients = root.section("clients");
  p.hub.max_clients = static_cast<std::size_t>(clients.integer_in_range("max_clients", 1, 1024));
  p.hub.queue_bytes = static_cast<std::size_t>(clients.integer_in_range("queue_bytes", 65536, 1 << 30));
  p.hub.drop_notice_interval_ns = static_cast<std::int64_t>(clients.in_range("drop_notice_interval_s", 0.01, 3600.0) * 1e9);
  config::Section limits = clients.section("rate_limits_hz");
  for (const auto& topic : limits.keys()) {
    if (std::find(known_topics.begin(), known_topics.end(), topic) == known_topics.end()) {
      limits.fail(topic, "is not a topic of the graph (pogo topic list --table) nor a derived channel");
    }
    p.rate_limits_hz.emplace_back(topic, limits.in_range(topic, 0.1, 10000.0));
  }
  limits.finish();
  clients.finish();
  p.view = view::load_view_params(root.section("view"));
  config::Section control = root.section("control");
  p.control.enabled = control.boolean("enabled");
  for (const int v : control.distinct_integers_in_range("vehicles", 0, 65535)) p.control.vehicles.push_back(static_cast<std::uint16_t>(v));
  p.control.repeat_s = control.in_range("repeat_s", 0.05, 10.0);
  p.control.answer_timeout_s = control.in_range("answer_timeout_s", p.control.repeat_s, 60.0);
  control.finish();
  p.hub.client_publish = p.control.enabled;
  return p;  // every field HubParams::validate checks was range-checked above, naming its key
}

}  // namespace pogo::foxglove_bridge
