#include <gtest/gtest.h>

#include "pogo/link/uri.hpp"

namespace pogo::link {
namespace {

TEST(LinkUri, ParsesRadioUris) {
  const auto u = parse_uri("radio://0/80/2M/E7E7E7E7E7");
  ASSERT_TRUE(u);
  const auto& r = std::get<RadioUri>(*u);
  EXPECT_EQ(r.device, 0);
  EXPECT_EQ(r.channel, 80);
  EXPECT_EQ(r.rate, DataRate::k2M);
  EXPECT_EQ(r.address, 0xE7E7E7E7E7ULL);
  EXPECT_TRUE(r.safelink);
  const auto short_form = parse_uri("radio://1/125/250K");
  ASSERT_TRUE(short_form);
  EXPECT_EQ(std::get<RadioUri>(*short_form).address, 0xE7E7E7E7E7ULL);
  EXPECT_EQ(std::get<RadioUri>(*short_form).rate, DataRate::k250K);
  EXPECT_FALSE(std::get<RadioUri>(*parse_uri("radio://0/90/1M/E7E7E7E702?safelink=0")).safelink);
  EXPECT_EQ(to_string(*parse_uri("radio://0/90/1M/e7e7e7e702")), "radio://0/90/1M/E7E7E7E702");
}

TEST(LinkUri, ParsesUdpUris) {
  const auto u = parse_uri("udp://127.0.0.1:19950");
  ASSERT_TRUE(u);
  EXPECT_EQ(std::get<UdpUri>(*u).port, 19950);
  EXPECT_EQ(to_string(*u), "udp://127.0.0.1:19950");
}

void expect_error(const char* uri, proto::Errc code, const char* words) {
  const auto u = parse_uri(uri);
  ASSERT_FALSE(u) << uri;
  EXPECT_EQ(u.error().code, code) << uri;
  EXPECT_NE(u.error().message.find(words), std::string::npos) << u.error().message;
}

TEST(LinkUri, ErrorsSayWhatIsWrong) {
  expect_error("usb://0/80/2M", proto::Errc::kBadValue, "unknown link scheme 'usb'");
  expect_error("radio://0/126/2M", proto::Errc::kOutOfRange, "channel must be 0..125");
  expect_error("radio://0/-1/2M", proto::Errc::kOutOfRange, "channel");
  expect_error("radio://0/80/3M", proto::Errc::kBadValue, "rate must be 250K, 1M or 2M");
  expect_error("radio://0/80/2M/E7E7", proto::Errc::kBadValue, "address must be 10 hex digits");
  expect_error("radio://0/80/2M/E7E7E7E7EG", proto::Errc::kBadValue, "address must be 10 hex digits");
  expect_error("radio://x/80/2M", proto::Errc::kBadValue, "bad device index");
  expect_error("radio://0/80", proto::Errc::kBadValue, "expected radio://");
  expect_error("radio://0/80/2M?fast=1", proto::Errc::kBadValue, "unknown option");
  expect_error("udp://127.0.0.1", proto::Errc::kBadValue, "expected udp://HOST:PORT");
  expect_error("udp://127.0.0.1:0", proto::Errc::kOutOfRange, "port must be 1..65535");
  expect_error("udp://cf.example:1234", proto::Errc::kBadValue, "IPv4 address");
  expect_error("nonsense", proto::Errc::kBadValue, "not a link URI");
}

}  // namespace
}  // namespace pogo::link
