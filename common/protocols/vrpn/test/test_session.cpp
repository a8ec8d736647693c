#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "golden.hpp"
#include "pogo/protocols/sockets.hpp"
#include "pogo/vrpn/tracker_client.hpp"
#include "pogo/vrpn/tracker_server.hpp"

namespace pogo::vrpn {
namespace {

using golden::Bytes;
constexpr const char* kLoopback = "127.0.0.1";
constexpr int kWaitMs = 2000;

ClientConfig client_config(std::uint16_t port, std::vector<TrackerBinding> bindings) {
  ClientConfig c;
  c.server = proto::Endpoint{kLoopback, port};
  c.bindings = std::move(bindings);
  c.connect_timeout_ms = kWaitMs;
  return c;
}

// The client's connect blocks on the server's cookie, so it runs beside the accepting side.
class Connecting {
 public:
  explicit Connecting(ClientConfig c) : thread_([this, c] { result_.emplace(TrackerClient::connect(c, {100, 0})); }) {}
  Result<TrackerClient> get() {
    thread_.join();
    return std::move(*result_);
  }

 private:
  std::optional<Result<TrackerClient>> result_;
  std::thread thread_;
};

std::vector<Pose> poll_until(TrackerClient& c, std::size_t count) {
  std::vector<Pose> out;
  for (int i = 0; i < 20 && out.size() < count; ++i) {
    auto got = c.poll(100);
    EXPECT_TRUE(got) << got.error().message;
    if (!got) break;
    out.insert(out.end(), got->begin(), got->end());
  }
  return out;
}

Error poll_until_error(TrackerClient& c) {
  for (int i = 0; i < 20; ++i) {
    auto got = c.poll(100);
    if (!got) return got.error();
  }
  return proto::make_error(Errc::kTimeout, "no error");
}

TEST(VrpnSession, TwoTrackersThroughOurServer) {
  ServerConfig sc;
  sc.port = 0;
  sc.trackers = {"ghost", "cf1", "cf2"};
  auto server = TrackerServer::listen(sc);
  ASSERT_TRUE(server) << server.error().message;

  Connecting connecting(client_config(server->port(), {{"cf1@127.0.0.1", 0, 7}, {"cf2", 0, 3}, {"cf2", 1, 4}}));
  ASSERT_TRUE(server->accept(kWaitMs, {100, 1}));
  auto client = connecting.get();
  ASSERT_TRUE(client) << client.error().message;
  ASSERT_TRUE(server->connected());

  const PosQuat cf1{0, {0.1, 0.2, 0.3}, {0.0, 0.0, 0.0, 1.0}};
  const PosQuat cf2a{0, {-1.0, 2.0, 0.5}, {0.5, 0.5, 0.5, 0.5}};
  const PosQuat cf2b{1, {4.0, 5.0, 6.0}, {1.0, 0.0, 0.0, 0.0}};
  ASSERT_TRUE(server->send_pose("cf1", cf1, {200, 10}));
  ASSERT_TRUE(server->send_pose("ghost", cf1, {200, 11}));                       // tracker nobody tracks
  ASSERT_TRUE(server->send_pose("cf1", PosQuat{9, {}, {0, 0, 0, 1}}, {200, 12}));  // unbound sensor
  ASSERT_TRUE(server->send_pose("cf2", cf2a, {200, 13}));
  ASSERT_TRUE(server->send_pose("cf2", cf2b, {200, 14}));

  const auto poses = poll_until(*client, 3);
  ASSERT_EQ(poses.size(), 3U);
  EXPECT_EQ(poses[0], (Pose{7, cf1.position_m, cf1.quat_xyzw, {200, 10}}));
  EXPECT_EQ(poses[1], (Pose{3, cf2a.position_m, cf2a.quat_xyzw, {200, 13}}));
  EXPECT_EQ(poses[2], (Pose{4, cf2b.position_m, cf2b.quat_xyzw, {200, 14}}));
  EXPECT_EQ(client->stats().poses, 3U);
  EXPECT_EQ(client->stats().unknown_sender, 1U);
  EXPECT_EQ(client->stats().unknown_sensor, 1U);
  EXPECT_EQ(client->stats().bad_pos_quat, 0U);
  EXPECT_TRUE(client->tracker_announced("cf1"));
  EXPECT_TRUE(client->tracker_announced("cf2@anywhere"));
  EXPECT_FALSE(client->tracker_announced("ghost"));

  // The client described itself: VRPN Control, cf1, cf2, four connection types and Pos_Quat.
  std::size_t described = 0;
  for (int i = 0; i < 20 && described < 8; ++i) {
    const auto n = server->service(100);
    ASSERT_TRUE(n) << n.error().message;
    described += *n;
  }
  EXPECT_EQ(described, 8U);

  server->disconnect();
  EXPECT_EQ(poll_until_error(*client).code, Errc::kClosed);
  EXPECT_EQ(client->poll(0).error().code, Errc::kClosed);  // and it stays closed
}

TEST(VrpnSession, ServerNoticesTheClientLeaving) {
  ServerConfig sc;
  sc.port = 0;
  sc.trackers = {"cf1"};
  auto server = TrackerServer::listen(sc);
  ASSERT_TRUE(server);
  {
    Connecting connecting(client_config(server->port(), {{"cf1", 0, 1}}));
    ASSERT_TRUE(server->accept(kWaitMs, {}));
    ASSERT_TRUE(connecting.get());
  }  // the client is destroyed here
  Error e{Errc::kTimeout, ""};
  for (int i = 0; i < 20; ++i) {
    const auto n = server->service(100);
    if (!n) {
      e = n.error();
      break;
    }
  }
  EXPECT_EQ(e.code, Errc::kClosed);
  EXPECT_EQ(server->send_pose("nope", {}, {}).error().code, Errc::kBadValue);
}

// A server written from the byte layout alone, sending one byte per segment.
class RawServer {
 public:
  RawServer() : listener_(std::move(proto::TcpListener::listen(kLoopback, 0)).value()) {}
  std::uint16_t port() const { return listener_.local_port(); }
  proto::TcpStream accept() { return std::move(listener_.accept(kWaitMs)).value(); }

 private:
  proto::TcpListener listener_;
};

void send_bytewise(const proto::TcpStream& s, const Bytes& b) {
  for (const std::uint8_t byte : b) ASSERT_TRUE(s.send_all(std::span(&byte, 1)));
}

TEST(VrpnSession, ClientReadsHandWrittenBytesOneAtATime) {
  RawServer raw;
  Connecting connecting(client_config(raw.port(), {{"cf1", 2, 11}}));
  const auto stream = raw.accept();
  send_bytewise(stream, golden::kCookie);
  Bytes theirs(kCookieSize);
  ASSERT_TRUE(stream.receive_exact(theirs, kWaitMs));
  EXPECT_EQ(theirs, golden::kCookie);
  auto client = connecting.get();
  ASSERT_TRUE(client) << client.error().message;

  send_bytewise(stream, golden::concat({&golden::kSenderCf1, &golden::kTypePosQuat, &golden::kPosQuatCf1}));
  const auto poses = poll_until(*client, 1);
  ASSERT_EQ(poses.size(), 1U);
  EXPECT_EQ(poses[0], (Pose{11, {1.0, -2.5, 0.125}, {0.5, -0.5, 0.5, 0.5}, {0x12345678, 0x0009ABCD}}));

  // A malformed description poisons the ids: an error now and on every later poll.
  Bytes bad = golden::kSenderCf1;
  bad[27] = 9;  // the name length no longer matches the body
  ASSERT_TRUE(stream.send_all(bad));
  const Error e = poll_until_error(*client);
  EXPECT_EQ(e.code, Errc::kTruncated);
  EXPECT_EQ(client->poll(0).error().code, Errc::kTruncated);
}

TEST(VrpnSession, ClientRejectsAnIncompatibleServer) {
  RawServer raw;
  Connecting connecting(client_config(raw.port(), {{"cf1", 0, 1}}));
  const auto stream = raw.accept();
  Bytes v8 = golden::kCookie;
  v8[12] = '8';
  ASSERT_TRUE(stream.send_all(v8));
  const auto client = connecting.get();
  ASSERT_FALSE(client);
  EXPECT_EQ(client.error().code, Errc::kBadVersion);
}

TEST(VrpnSession, SilentServerTimesOut) {
  RawServer raw;  // never accepts: the kernel completes the TCP connect, nobody sends a cookie
  auto c = client_config(raw.port(), {{"cf1", 0, 1}});
  c.connect_timeout_ms = 100;
  const auto client = TrackerClient::connect(c, {});
  ASSERT_FALSE(client);
  EXPECT_EQ(client.error().code, Errc::kTimeout);
}

TEST(VrpnSession, ConfigIsCheckedBeforeConnecting) {
  // Port 1 on loopback: if validation let these through, the connect would fail with kIo instead.
  EXPECT_EQ(TrackerClient::connect(client_config(1, {}), {}).error().code, Errc::kBadValue);
  EXPECT_EQ(TrackerClient::connect(client_config(1, {{"cf1", 0, 1}, {"cf1@host", 0, 2}}), {}).error().code,
            Errc::kBadValue);
  EXPECT_EQ(TrackerClient::connect(client_config(1, {{"@host", 0, 1}}), {}).error().code, Errc::kBadValue);
  EXPECT_EQ(TrackerClient::connect(client_config(1, {{std::string(200, 'a'), 0, 1}}), {}).error().code,
            Errc::kOversized);
  ServerConfig sc;
  sc.port = 0;
  EXPECT_EQ(TrackerServer::listen(sc).error().code, Errc::kBadValue);
  sc.trackers = {"cf1", "cf1"};
  EXPECT_EQ(TrackerServer::listen(sc).error().code, Errc::kBadValue);
}

}  // namespace
}  // namespace pogo::vrpn
