#include <gtest/gtest.h>

#include "pogo/foxglove_bridge/params.hpp"

namespace pogo::foxglove_bridge {
namespace {

constexpr const char* kGood = R"(
server:
  address: 127.0.0.1
  port: 8765
  name: pogodrone
clients:
  max_clients: 16
  queue_bytes: 4194304
  drop_notice_interval_s: 1.0
  rate_limits_hz:
    pogo/radio/telemetry: 30
view:
  stick_rest_length_m: 0.01788
  stick_min_length_m: 0.004
  trail_s: 2.0
  scene_rate_hz: 30
  world_frame: world
control:
  enabled: false
  vehicles: [1]
  repeat_s: 0.5
  answer_timeout_s: 3.0
)";

BridgeParams load(const std::string& yaml) {
  return load_bridge_params(config::ParamFile::from_string(yaml, "bridge.yaml").root(), {"pogo/state", "pogo/radio/telemetry"});
}

void expect_error(const std::string& yaml, const std::string& key) {
  try {
    load(yaml);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const config::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bridge.yaml"), std::string::npos) << e.what();
  }
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(FoxgloveBridgeParams, AGoodFileLoads) {
  const auto p = load(kGood);
  EXPECT_EQ(p.address, "127.0.0.1");
  EXPECT_EQ(p.port, 8765);
  EXPECT_EQ(p.hub.name, "pogodrone");
  EXPECT_EQ(p.hub.max_clients, 16u);
  EXPECT_EQ(p.hub.queue_bytes, 4194304u);
  EXPECT_EQ(p.hub.drop_notice_interval_ns, 1'000'000'000);
  ASSERT_EQ(p.rate_limits_hz.size(), 1u);
  EXPECT_EQ(p.rate_limits_hz[0].first, "pogo/radio/telemetry");
  EXPECT_EQ(p.rate_limits_hz[0].second, 30.0);
  EXPECT_TRUE(load(with("rate_limits_hz:\n    pogo/radio/telemetry: 30", "rate_limits_hz: {}")).rate_limits_hz.empty());
}

TEST(FoxgloveBridgeParams, TheShippedFileServesLoopbackOnFoxglovesPort) {
  const auto p = load_bridge_params(config::ParamFile::load(POGO_FOXGLOVE_BRIDGE_YAML).root(),
                                    {"pogo/radio/telemetry", "pogo/view/transforms"});
  EXPECT_EQ(p.address, "127.0.0.1");  // a wider bind exposes the graph unauthenticated: never the shipped default
  EXPECT_EQ(p.port, 8765);
  EXPECT_NO_THROW(p.hub.validate());
  EXPECT_FALSE(p.control.enabled);  // goals from a browser only when a lab turns them on
  EXPECT_FALSE(p.hub.client_publish);
}

TEST(FoxgloveBridgeParams, MissingUnknownAndOutOfRangeKeysAreNamed) {
  expect_error(with("address: 127.0.0.1", "address: localhost"), "server.address");
  expect_error(with("port: 8765", "port: 70000"), "server.port");
  expect_error(with("  port: 8765\n", ""), "server.port");
  expect_error(with("queue_bytes: 4194304", "queue_bytes: 100"), "clients.queue_bytes");
  expect_error(with("max_clients: 16", "max_clients: 0"), "clients.max_clients");
  expect_error(with("drop_notice_interval_s: 1.0", "drop_notice_interval_s: 0"), "clients.drop_notice_interval_s");
  expect_error(with("  rate_limits_hz:", "  colour: red\n  rate_limits_hz:"), "clients.colour");
  expect_error(with("  world_frame: world\n", "  world_frame: world\n  colour: red\n"), "view.colour");
  expect_error(std::string(kGood) + "  colour: red\n", "control.colour");
  expect_error(with("enabled: false", "enabled: maybe"), "control.enabled");
  expect_error(with("vehicles: [1]", "vehicles: []"), "control.vehicles");
  expect_error(with("answer_timeout_s: 3.0", "answer_timeout_s: 0.1"), "control.answer_timeout_s");
  expect_error(with("stick_min_length_m: 0.004", "stick_min_length_m: 0.02"), "view.stick_min_length_m");
  expect_error(with("trail_s: 2.0", "trail_s: 100"), "view.trail_s");
  expect_error(with("world_frame: world\n", ""), "view.world_frame");
  expect_error(with("pogo/radio/telemetry: 30", "pogo/radio/telemetri: 30"), "clients.rate_limits_hz.pogo/radio/telemetri");
  expect_error(with("pogo/radio/telemetry: 30", "pogo/radio/telemetry: 0"), "clients.rate_limits_hz.pogo/radio/telemetry");
}

}  // namespace
}  // namespace pogo::foxglove_bridge
