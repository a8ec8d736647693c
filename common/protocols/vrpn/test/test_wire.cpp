#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "golden.hpp"
#include "pogo/protocols/bytes.hpp"
#include "pogo/vrpn/wire.hpp"

namespace pogo::vrpn {
namespace {

using golden::Bytes;

const PosQuat kCf1Report{2, {1.0, -2.5, 0.125}, {0.5, -0.5, 0.5, 0.5}};
const TimeVal kCf1Time{0x12345678, 0x0009ABCD};

Bytes with(Bytes b, std::size_t at, std::uint8_t v) {
  b.at(at) = v;
  return b;
}

Bytes header(std::uint32_t length, std::int32_t sender = 0, std::int32_t type = 0) {
  proto::ByteWriter w;
  w.be(length).be(std::int32_t{0}).be(std::int32_t{0}).be(sender).be(type).be(std::uint32_t{0});
  return w.take();
}

// ---- cookie ------------------------------------------------------------------------------------

TEST(VrpnCookie, EncodesTheGoldenBytes) {
  const auto c = encode_cookie(0);
  ASSERT_TRUE(c);
  EXPECT_EQ(Bytes(c->begin(), c->end()), golden::kCookie);
  const auto logging = encode_cookie(3);
  ASSERT_TRUE(logging);
  EXPECT_EQ((*logging)[18], '3');
  EXPECT_EQ(encode_cookie(4).error().code, Errc::kOutOfRange);
  EXPECT_EQ(encode_cookie(-1).error().code, Errc::kOutOfRange);
}

TEST(VrpnCookie, DecodesOursAndAcceptsOtherMinorVersions) {
  const auto c = decode_cookie(golden::kCookie);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(*c, (Cookie{7, 35, 0}));
  // VRPN only compares through the last '.', so 07.xx peers interoperate.
  const auto older = decode_cookie(with(with(golden::kCookie, 14, '2'), 15, '0'));
  ASSERT_TRUE(older);
  EXPECT_EQ(*older, (Cookie{7, 20, 0}));
  const auto logging = decode_cookie(with(golden::kCookie, 18, '2'));
  ASSERT_TRUE(logging);
  EXPECT_EQ(logging->log_mode, 2);
  // VRPN does not read past the log-mode digit, and neither do we.
  EXPECT_TRUE(decode_cookie(with(golden::kCookie, 23, 'x')));
}

TEST(VrpnCookie, RejectsOtherMajorVersions) {
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 12, '8')).error().code, Errc::kBadVersion);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 11, '1')).error().code, Errc::kBadVersion);
  const Bytes file_magic = with(with(with(with(golden::kCookie, 12, '4'), 14, '0'), 15, '0'), 11, '0');
  EXPECT_EQ(decode_cookie(file_magic).error().code, Errc::kBadVersion);
}

TEST(VrpnCookie, RejectsGarbage) {
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 0, 'V')).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 13, ',')).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 12, 'x')).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 15, ' ')).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 17, 0)).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 18, '4')).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(with(golden::kCookie, 18, 0)).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_cookie(Bytes(24, 0xFF)).error().code, Errc::kBadValue);
}

TEST(VrpnCookie, EveryTruncationIsAnError) {
  for (std::size_t n = 0; n < kCookieSize; ++n) {
    const auto c = decode_cookie(std::span(golden::kCookie).first(n));
    ASSERT_FALSE(c) << n;
    EXPECT_EQ(c.error().code, Errc::kTruncated) << n;
  }
}

// ---- framing -----------------------------------------------------------------------------------

TEST(VrpnFraming, PaddingRoundsUpToEight) {
  EXPECT_EQ(padded(0), 0U);
  EXPECT_EQ(padded(1), 8U);
  EXPECT_EQ(padded(8), 8U);
  EXPECT_EQ(padded(26), 32U);
  EXPECT_EQ(padded(64), 64U);
}

TEST(VrpnFraming, DecodesTheGoldenHeader) {
  const auto h = decode_header(golden::kPosQuatCf1);
  ASSERT_TRUE(h) << h.error().message;
  EXPECT_EQ(h->body_bytes, 64U);
  EXPECT_EQ(h->time, kCf1Time);
  EXPECT_EQ(h->sender, 1);
  EXPECT_EQ(h->type, 7);
  EXPECT_EQ(h->wire_bytes(), golden::kPosQuatCf1.size());
}

TEST(VrpnFraming, EncodesTheGoldenMessages) {
  const auto body = golden::body_of(golden::kPosQuatCf1, 64);
  const auto m = encode_message({kCf1Time, 1, 7, body}, 2);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, golden::kPosQuatCf1);

  const auto sender = encode_sender_description(1, "cf1", {100, 5}, 0);
  ASSERT_TRUE(sender);
  EXPECT_EQ(*sender, golden::kSenderCf1);
  const auto type = encode_type_description(7, kPosQuatType, {100, 5}, 1);
  ASSERT_TRUE(type);
  EXPECT_EQ(*type, golden::kTypePosQuat);
}

TEST(VrpnFraming, RoundTripsEveryBodySize) {
  for (std::size_t n = 0; n <= 33; ++n) {
    Bytes body(n);
    for (std::size_t i = 0; i < n; ++i) body[i] = static_cast<std::uint8_t>(i * 37 + 1);
    const auto wire = encode_message({{-3, 999999}, 42, -7, body}, 9);
    ASSERT_TRUE(wire);
    EXPECT_EQ(wire->size(), kHeaderSize + padded(n));
    EXPECT_EQ(wire->size() % kAlign, 0U);
    const auto back = decode_message(*wire);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, (Message{{-3, 999999}, 42, -7, body}));
  }
}

TEST(VrpnFraming, EveryTruncationIsAnError) {
  for (std::size_t n = 0; n < golden::kPosQuatCf1.size(); ++n) {
    const auto m = decode_message(std::span(golden::kPosQuatCf1).first(n));
    ASSERT_FALSE(m) << n;
    EXPECT_EQ(m.error().code, Errc::kTruncated) << n;
    if (n < kHeaderSize) {
      EXPECT_EQ(decode_header(std::span(golden::kPosQuatCf1).first(n)).error().code, Errc::kTruncated);
    }
  }
  Bytes longer = golden::kPosQuatCf1;
  longer.push_back(0);
  EXPECT_EQ(decode_message(longer).error().code, Errc::kBadValue);
}

TEST(VrpnFraming, RejectsAbsurdLengths) {
  EXPECT_EQ(decode_header(header(0)).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_header(header(23)).error().code, Errc::kBadValue);
  EXPECT_TRUE(decode_header(header(24)));
  EXPECT_TRUE(decode_header(header(kMaxMessageBytes)));
  EXPECT_TRUE(decode_header(header(kMaxMessageBytes - 7)));
  EXPECT_EQ(decode_header(header(129), 132).error().code, Errc::kOversized);  // only the padding overflows
  EXPECT_EQ(decode_header(header(kMaxMessageBytes + 1)).error().code, Errc::kOversized);
  EXPECT_EQ(decode_header(header(0x7FFFFFFF)).error().code, Errc::kOversized);
  EXPECT_EQ(decode_header(header(0xFFFFFFFF)).error().code, Errc::kOversized);
  EXPECT_EQ(decode_header(header(200), 128).error().code, Errc::kOversized);
  EXPECT_EQ(encode_message({{}, 0, 0, Bytes(kMaxMessageBytes)}).error().code, Errc::kOversized);
}

// ---- system messages ---------------------------------------------------------------------------

Message decoded(const Bytes& wire) {
  auto m = decode_message(wire);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : Message{};
}

TEST(VrpnSystem, DecodesDescriptions) {
  const auto s = decode_system_message(decoded(golden::kSenderCf1).view());
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(std::get<SenderDescription>(*s), (SenderDescription{1, "cf1"}));
  const auto t = decode_system_message(decoded(golden::kTypePosQuat).view());
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(std::get<TypeDescription>(*t), (TypeDescription{7, std::string(kPosQuatType)}));
}

TEST(VrpnSystem, DecodesUdpLogAndDisconnect) {
  const Bytes host = {'1', '2', '7', '.', '0', '.', '0', '.', '1', 0};
  const auto udp = decode_system_message({{}, 51221, system_type::kUdpDescription, host});
  ASSERT_TRUE(udp) << udp.error().message;
  EXPECT_EQ(std::get<UdpDescription>(*udp), (UdpDescription{"127.0.0.1", 51221}));

  proto::ByteWriter w;
  w.be(std::int32_t{2}).be(std::int32_t{3}).cstring("in").cstring("out");
  const auto log = decode_system_message({{}, 3, system_type::kLogDescription, w.data()});
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(std::get<LogDescription>(*log), (LogDescription{3, "in", "out"}));

  const auto bye = decode_system_message({{}, 0, system_type::kDisconnect, {}});
  ASSERT_TRUE(bye);
  EXPECT_TRUE(std::holds_alternative<Disconnect>(*bye));
}

TEST(VrpnSystem, RejectsMalformedBodies) {
  const auto desc = [](std::int32_t id, const Bytes& body) {
    return decode_system_message({{}, id, system_type::kSenderDescription, body});
  };
  const Bytes good = golden::body_of(golden::kSenderCf1, 8);
  for (std::size_t n = 0; n < good.size(); ++n) {
    const auto r = desc(1, Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n)));
    ASSERT_FALSE(r) << n;
    EXPECT_EQ(r.error().code, Errc::kTruncated) << n;
  }
  EXPECT_EQ(desc(-1, good).error().code, Errc::kBadValue);
  EXPECT_EQ(desc(kMaxRemoteId + 1, good).error().code, Errc::kBadValue);
  EXPECT_EQ(desc(1, with(good, 7, 'x')).error().code, Errc::kBadValue);       // no NUL
  EXPECT_EQ(desc(1, with(good, 5, 0)).error().code, Errc::kBadValue);         // NUL inside
  EXPECT_EQ(desc(1, with(good, 3, 3)).error().code, Errc::kBadValue);         // length short of the body
  EXPECT_EQ(desc(1, with(good, 0, 0x80)).error().code, Errc::kBadValue);      // negative length
  EXPECT_EQ(desc(1, with(good, 3, 1)).error().code, Errc::kBadValue);         // empty name
  EXPECT_EQ(desc(1, Bytes(kMaxDescriptionBody + 1, 'a')).error().code, Errc::kOversized);

  EXPECT_EQ(decode_system_message({{}, 70000, system_type::kUdpDescription, Bytes{'a', 0}}).error().code,
            Errc::kBadValue);
  EXPECT_EQ(decode_system_message({{}, 1, system_type::kUdpDescription, Bytes{'a', 'b'}}).error().code,
            Errc::kBadValue);
  EXPECT_EQ(decode_system_message({{}, 4, system_type::kLogDescription, Bytes(10)}).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_system_message({{}, 1, system_type::kLogDescription, Bytes(7)}).error().code, Errc::kTruncated);
  EXPECT_EQ(decode_system_message({{}, 0, system_type::kDisconnect, Bytes(1)}).error().code, Errc::kBadValue);
  EXPECT_EQ(decode_system_message({{}, 0, -6, {}}).error().code, Errc::kUnknownType);
  EXPECT_EQ(decode_system_message({{}, 0, 3, {}}).error().code, Errc::kUnknownType);
}

TEST(VrpnSystem, EncoderRefusesNamesVrpnCannotHold) {
  EXPECT_TRUE(encode_sender_description(0, std::string(kMaxNameLength, 'a'), {}));
  EXPECT_EQ(encode_sender_description(0, std::string(kMaxNameLength + 1, 'a'), {}).error().code, Errc::kOversized);
  EXPECT_EQ(encode_type_description(0, "", {}).error().code, Errc::kBadValue);
  EXPECT_EQ(encode_type_description(0, std::string("a\0b", 3), {}).error().code, Errc::kBadValue);
  EXPECT_EQ(encode_type_description(-2, "x", {}).error().code, Errc::kBadValue);
  // The longest name still fits VRPN's 100-byte limit and decodes back.
  const auto wire = encode_sender_description(5, std::string(kMaxNameLength, 'z'), {});
  const auto back = decode_system_message(decoded(*wire).view());
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(std::get<SenderDescription>(*back).name.size(), kMaxNameLength);
}

// ---- Pos_Quat ----------------------------------------------------------------------------------

TEST(VrpnPosQuat, GoldenBodyBothWays) {
  const Bytes body = golden::body_of(golden::kPosQuatCf1, 64);
  const auto p = decode_pos_quat(body);
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(*p, kCf1Report);
  const auto e = encode_pos_quat(kCf1Report);
  ASSERT_TRUE(e);
  EXPECT_EQ(*e, body);
}

TEST(VrpnPosQuat, RoundTripsAndIgnoresThePaddingWord) {
  const PosQuat p{-17, {1e-300, -0.0, 6.02e23}, {0.1, 0.2, 0.3, 0.927}};
  auto wire = encode_pos_quat(p);
  ASSERT_TRUE(wire);
  (*wire)[5] = 0xAA;
  const auto back = decode_pos_quat(*wire);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, p);
  EXPECT_TRUE(std::signbit(back->position_m[1]));
}

TEST(VrpnPosQuat, RejectsBadBodies) {
  const Bytes body = golden::body_of(golden::kPosQuatCf1, 64);
  for (std::size_t n = 0; n < body.size(); ++n) {
    const auto r = decode_pos_quat(std::span(body).first(n));
    ASSERT_FALSE(r) << n;
    EXPECT_EQ(r.error().code, Errc::kTruncated) << n;
  }
  Bytes longer = body;
  longer.push_back(0);
  EXPECT_EQ(decode_pos_quat(longer).error().code, Errc::kOversized);
  Bytes nan = body;
  nan[8] = 0x7F;
  nan[9] = 0xF8;  // quiet NaN in position x
  EXPECT_EQ(decode_pos_quat(nan).error().code, Errc::kBadValue);
  Bytes inf = body;
  inf[56] = 0x7F;
  inf[57] = 0xF0;  // +inf in quaternion w
  EXPECT_EQ(decode_pos_quat(inf).error().code, Errc::kBadValue);

  PosQuat bad = kCf1Report;
  bad.quat_xyzw[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(encode_pos_quat(bad).error().code, Errc::kNonFinite);
}

TEST(VrpnNames, ServiceNameIsThePartBeforeTheAt) {
  EXPECT_EQ(service_name("cf1@192.168.1.10:3883"), "cf1");
  EXPECT_EQ(service_name("cf1@tcp://host"), "cf1");
  EXPECT_EQ(service_name("cf1"), "cf1");
  EXPECT_EQ(service_name("@host"), "");
}

}  // namespace
}  // namespace pogo::vrpn
