// Client and server over UDP unicast on 127.0.0.1 only, driven from one thread where possible so the
// handshake is deterministic. Times are made up: neither side reads a clock.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "param_name.hpp"
#include "pogo/natnet/client.hpp"
#include "pogo/natnet/dispatch.hpp"
#include "pogo/natnet/server.hpp"

namespace pogo::natnet {
namespace {

using Kind = ClientEvent::Kind;
constexpr const char* kLoopback = "127.0.0.1";
constexpr int kWaitMs = 1000;

ServerConfig server_config(Bitstream v) {
  ServerConfig c;
  c.bind_address = kLoopback;
  c.command_port = 0;
  c.data_port = 0;
  c.bitstream = v;
  c.client_timeout_s = 5.0;
  return c;
}

ClientConfig client_config(const Server& server) {
  ClientConfig c;
  c.server_address = kLoopback;
  c.command_port = server.command_port();
  c.local_address = kLoopback;
  c.axis = AxisConversion::kNone;
  return c;
}

ModelDef drone_model() {
  ModelDef m;
  m.rigid_bodies.push_back(RigidBodyDescription{"cf", 3, -1, {}, {{{0.01f, 0, 0}, 0, ""}}});
  return m;
}

FrameOfData frame(std::int32_t n) {
  FrameOfData f;
  f.frame_number = n;
  f.rigid_bodies.push_back(RigidBody{3, {0.1f * static_cast<float>(n), 1.0f, 0.2f}, {0, 0, 0, 1}, 0.0005f, 1});
  f.timing.timestamp_s = n / 100.0;
  return f;
}

/// Runs the handshake step by step: the client sends, the server answers, the client reads.
void handshake(Client& client, Server& server, double now_s) {
  ASSERT_TRUE(client.start(now_s));
  ASSERT_EQ(*server.poll(now_s, kWaitMs), 1u);
  auto e = client.receive(kWaitMs);
  ASSERT_TRUE(e) << e.error().message;
  ASSERT_EQ(e->kind, Kind::kServerInfo);
  ASSERT_EQ(*server.poll(now_s, kWaitMs), 1u);
  e = client.receive(kWaitMs);
  ASSERT_TRUE(e) << e.error().message;
  ASSERT_EQ(e->kind, Kind::kModelDef);
  ASSERT_TRUE(client.ready());
}

class ClientServer : public ::testing::TestWithParam<Bitstream> {};

TEST_P(ClientServer, HandshakeThenFrames) {
  const Bitstream v = GetParam();
  auto server = Server::open(server_config(v));
  ASSERT_TRUE(server) << server.error().message;
  server->set_model_def(drone_model());
  auto client = Client::open(client_config(*server));
  ASSERT_TRUE(client) << client.error().message;

  handshake(*client, *server, 0.0);
  EXPECT_EQ(client->bitstream(), v);
  EXPECT_EQ(client->server_info()->data_port, server->data_port());
  EXPECT_EQ(client->server_info()->app_name, "Motive");
  EXPECT_EQ(*client->model_def(), drone_model());
  ASSERT_EQ(server->clients().size(), 1u);
  EXPECT_EQ(server->clients()[0].endpoint.port, client->local_port());

  for (std::int32_t n = 1; n <= 3; ++n) {
    const double t = 0.01 * n;
    ASSERT_TRUE(server->publish(frame(n), t));
    const auto got = client->poll_frame(t, kWaitMs);
    ASSERT_TRUE(got) << got.error().message;
    EXPECT_EQ(*got, frame(n));
  }
  EXPECT_EQ(server->stats().frames_sent, 3u);
}

INSTANTIATE_TEST_SUITE_P(AllBitstreams, ClientServer, ::testing::ValuesIn(kAllBitstreams),
                         test::bitstream_param_name);

TEST(ClientServerUnicast, KeepaliveKeepsTheClientAndSilenceForgetsIt) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  auto client = Client::open(client_config(*server));
  ASSERT_TRUE(client);
  handshake(*client, *server, 0.0);

  // Not due yet: nothing is sent, so the server has nothing to read.
  ASSERT_TRUE(client->keep_alive(0.5));
  EXPECT_EQ(*server->poll(0.5, 0), 0u);
  ASSERT_TRUE(client->keep_alive(1.0));
  EXPECT_EQ(*server->poll(1.0, kWaitMs), 1u);
  EXPECT_EQ(server->clients().at(0).last_heard_s, 1.0);

  ASSERT_TRUE(server->publish(frame(1), 5.9));
  EXPECT_EQ(server->clients().size(), 1u);
  ASSERT_TRUE(server->publish(frame(2), 6.1));  // 5.1 s of silence
  EXPECT_TRUE(server->clients().empty());
}

TEST(ClientServerUnicast, DisconnectForgetsTheClient) {
  auto server = Server::open(server_config(Bitstream::k4_0));
  ASSERT_TRUE(server);
  auto client = Client::open(client_config(*server));
  ASSERT_TRUE(client);
  handshake(*client, *server, 0.0);
  ASSERT_TRUE(client->disconnect());
  EXPECT_EQ(*server->poll(0.1, kWaitMs), 1u);
  EXPECT_TRUE(server->clients().empty());
  EXPECT_FALSE(client->ready());
}

TEST(ClientServerUnicast, ServerHonoursTheRequestedBitstream) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  ClientConfig c = client_config(*server);
  c.requested_bitstream = Bitstream::k3_1;
  auto client = Client::open(c);
  ASSERT_TRUE(client);
  handshake(*client, *server, 0.0);
  EXPECT_EQ(client->bitstream(), Bitstream::k3_1);
  EXPECT_EQ(server->clients().at(0).bitstream, Bitstream::k3_1);
  ASSERT_TRUE(server->publish(frame(7), 0.1));
  EXPECT_EQ(*client->poll_frame(0.1, kWaitMs), frame(7));
}

TEST(ClientServerUnicast, AxisConversionAppliesToReceivedFrames) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  ClientConfig c = client_config(*server);
  c.axis = AxisConversion::kYUpToZUp;
  auto client = Client::open(c);
  ASSERT_TRUE(client);
  handshake(*client, *server, 0.0);
  ASSERT_TRUE(server->publish(frame(10), 0.1));  // position (1.0, 1.0, 0.2) Y-up
  const auto got = client->poll_frame(0.1, kWaitMs);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->rigid_bodies.at(0).position_m, (Vec3{1.0f, -0.2f, 1.0f}));
}

TEST(ClientServerUnicast, ModelsChangedFlagMakesTheClientAskAgain) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  auto client = Client::open(client_config(*server));
  ASSERT_TRUE(client);
  handshake(*client, *server, 0.0);
  ModelDef bigger = drone_model();
  bigger.rigid_bodies.push_back(RigidBodyDescription{"pogo", 4, -1, {}, {}});
  server->set_model_def(bigger);
  FrameOfData f = frame(1);
  f.params = kFrameModelsChanged;
  ASSERT_TRUE(server->publish(f, 0.1));
  ASSERT_TRUE(client->poll_frame(0.1, kWaitMs));
  EXPECT_EQ(*server->poll(0.1, kWaitMs), 1u);
  const auto e = client->receive(kWaitMs);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, Kind::kModelDef);
  EXPECT_EQ(client->model_def()->rigid_bodies.size(), 2u);
}

TEST(ClientServerUnicast, BlockingConnectAgainstAServerThread) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  server->set_model_def(drone_model());
  auto client = Client::open(client_config(*server));
  ASSERT_TRUE(client);
  std::atomic<bool> stop{false};
  std::thread serve([&] {
    while (!stop) (void)server->poll(0.0, 20);
  });
  const auto s = client->connect(0.0, kWaitMs);
  stop = true;
  serve.join();
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_TRUE(client->ready());
}

TEST(ClientServerUnicast, FramesComeFromTheDataPortToTheConnectSocket) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  auto raw = proto::UdpSocket::bind(kLoopback, 0);
  ASSERT_TRUE(raw);
  const proto::Endpoint command{kLoopback, server->command_port()};
  ASSERT_TRUE(raw->send_to(*encode(ConnectRequest{}), command));
  ASSERT_EQ(*server->poll(0.0, kWaitMs), 1u);
  const auto info = raw->receive(kWaitMs);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->from.port, server->command_port());
  EXPECT_EQ(decode_server_info(info->bytes)->natnet_version, (VersionBytes{4, 1, 0, 0}));

  ASSERT_TRUE(server->publish(frame(5), 0.0));
  const auto f = raw->receive(kWaitMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->from.port, server->data_port());
  EXPECT_EQ(decode_frame(f->bytes, Bitstream::k4_1)->frame_number, 5);

  // REQUEST_FRAMEOFDATA gets the last frame back; KEEPALIVE gets nothing.
  ASSERT_TRUE(raw->send_to(*encode(FrameRequest{}), command));
  ASSERT_TRUE(raw->send_to(*encode(KeepAlive{}), command));
  ASSERT_EQ(*server->poll(0.0, kWaitMs), 2u);
  const auto again = raw->receive(kWaitMs);
  ASSERT_TRUE(again);
  EXPECT_EQ(decode_frame(again->bytes, Bitstream::k4_1)->frame_number, 5);
  EXPECT_EQ(raw->receive(50).error().code, proto::Errc::kTimeout);
}

TEST(ClientServerUnicast, UnknownRequestsAndGarbage) {
  auto server = Server::open(server_config(Bitstream::k4_1));
  ASSERT_TRUE(server);
  auto client = Client::open(client_config(*server));
  ASSERT_TRUE(client);
  handshake(*client, *server, 0.0);
  auto raw = proto::UdpSocket::bind(kLoopback, 0);
  ASSERT_TRUE(raw);
  const proto::Endpoint command{kLoopback, server->command_port()};

  const Bytes bitstream_command{2, 0, 10, 0, 'B', 'i', 't', 's', 't', 'r', 'e', 'a', 'm', 0};  // NAT_REQUEST
  ASSERT_TRUE(raw->send_to(bitstream_command, command));
  ASSERT_TRUE(raw->send_to(Bytes{1, 2, 3}, command));
  ASSERT_TRUE(raw->send_to(Bytes{0, 0, 9, 0}, command));    // CONNECT claiming 9 missing bytes
  ASSERT_TRUE(raw->send_to(Bytes{100, 0, 0, 0}, command));  // an answer, which gets none
  ASSERT_EQ(*server->poll(0.0, kWaitMs), 4u);
  EXPECT_EQ(server->stats().unrecognized, 2u);
  EXPECT_EQ(server->stats().malformed, 2u);
  const auto reply = raw->receive(kWaitMs);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->bytes, (Bytes{100, 0, 0, 0}));
  EXPECT_EQ(raw->receive(50).error().code, proto::Errc::kTimeout);
  EXPECT_EQ(server->clients().size(), 1u);  // only the real client
}

TEST(ClientServerUnicast, AServerOfAnotherVersionIsRefused) {
  auto fake = proto::UdpSocket::bind(kLoopback, 0);
  ASSERT_TRUE(fake);
  ClientConfig c;
  c.server_address = kLoopback;
  c.command_port = fake->local_port();
  c.local_address = kLoopback;
  auto client = Client::open(c);
  ASSERT_TRUE(client);
  ASSERT_TRUE(client->start(0.0));
  const auto connect = fake->receive(kWaitMs);
  ASSERT_TRUE(connect);
  ASSERT_TRUE(decode_connect(connect->bytes));

  ServerInfo old;
  old.app_name = "Motive";
  old.natnet_version = {2, 10, 0, 0};
  ASSERT_TRUE(fake->send_to(*encode(old), connect->from));
  const auto e = client->receive(kWaitMs);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().code, proto::Errc::kBadVersion);
  EXPECT_FALSE(client->ready());

  // Nothing answers: the client times out instead of hanging.
  EXPECT_EQ(client->poll_frame(0.0, 20).error().code, proto::Errc::kTimeout);
}

TEST(ClientServerUnicast, FramesBeforeServerInfoAreIgnored) {
  auto fake = proto::UdpSocket::bind(kLoopback, 0);
  ASSERT_TRUE(fake);
  ClientConfig c;
  c.server_address = kLoopback;
  c.command_port = fake->local_port();
  c.local_address = kLoopback;
  auto client = Client::open(c);
  ASSERT_TRUE(client);
  ASSERT_TRUE(client->start(0.0));
  const auto connect = fake->receive(kWaitMs);
  ASSERT_TRUE(connect);
  ASSERT_TRUE(fake->send_to(*encode(frame(1), Bitstream::k4_1), connect->from));
  const auto e = client->receive(kWaitMs);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, Kind::kIgnored);
}

}  // namespace
}  // namespace pogo::natnet
