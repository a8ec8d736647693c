#include "mcap_test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>

namespace pogo::mcap::test {

Recording write_recording(const std::string& path, const RecordingSpec& spec) {
  Recording rec;
  auto opened = Writer::open(path, spec.options);
  EXPECT_TRUE(opened.ok()) << (opened.ok() ? "" : opened.error().message);
  if (!opened.ok()) return rec;
  Writer w = std::move(opened).value();
  const std::uint16_t pose = *w.add_schema("pogo::msg::MocapPose", "omgidl", "module pogo { module msg { struct MocapPose { double x; }; }; };");
  const std::uint16_t state = *w.add_schema("pogo::msg::VehicleState", "omgidl", "module pogo { module msg { struct VehicleState { double z; }; }; };");
  const std::uint16_t status = *w.add_schema("pogo::msg::ServiceStatus", "omgidl", "struct ServiceStatus { string name; };");
  struct Ch {
    std::uint16_t id;
    std::string topic;
    std::uint32_t sequence = 0;
  };
  std::vector<Ch> channels = {
      {*w.add_channel(pose, "pogo/mocap/pose", "cdr", {{"qos", "stream"}}), "pogo/mocap/pose"},
      {*w.add_channel(state, "pogo/state", "cdr"), "pogo/state"},
      {*w.add_channel(state, "pogo/emulator/truth", "cdr"), "pogo/emulator/truth"},
      {*w.add_channel(status, "pogo/status", "cdr", {{"publisher", "estimator"}}), "pogo/status"},
      {*w.add_channel(status, "pogo/status", "cdr", {{"publisher", "controller"}}), "pogo/status"},
  };
  (void)w.add_channel(0, "pogo/never/used", "json");
  if (spec.with_metadata) {
    EXPECT_TRUE(w.add_metadata("run", {{"vehicle", "1"}, {"mode", "bounce"}}).ok());
  }

  std::mt19937 rng(spec.seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(channels.size()) - 1);
  std::uniform_int_distribution<int> length(0, 400);
  std::uniform_int_distribution<std::uint64_t> jitter(0, spec.jitter_ns);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t i = 0; i < spec.messages; ++i) {
    Ch& ch = channels[static_cast<std::size_t>(pick(rng))];
    Written m;
    m.topic = ch.topic;
    m.channel_id = ch.id;
    m.sequence = ch.sequence++;
    m.log_time_ns = 1'700'000'000'000'000'000ull + i * spec.period_ns + (spec.jitter_ns > 0 ? jitter(rng) : 0);
    m.publish_time_ns = m.log_time_ns - 1000;
    m.data.resize(static_cast<std::size_t>(length(rng)));
    for (auto& b : m.data) b = static_cast<std::uint8_t>(byte(rng));
    m.chunk = w.statistics().chunk_count;
    const auto s = w.write(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    rec.messages.push_back(std::move(m));
    if (spec.with_metadata && i == spec.messages / 2) {
      EXPECT_TRUE(w.add_metadata("midway", {{"i", std::to_string(i)}}).ok());
    }
  }
  const auto closed = w.close();
  EXPECT_TRUE(closed.ok()) << (closed.ok() ? "" : closed.error().message);
  rec.statistics = w.statistics();
  rec.bytes = w.bytes_written();
  return rec;
}

std::vector<Written> in_log_time_order(std::vector<Written> messages) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const Written& a, const Written& b) { return a.log_time_ns < b.log_time_ns; });
  return messages;
}

ReadBack read_all(const Reader& reader, const MessageFilter& filter) {
  ReadBack out;
  out.status = reader.for_each_message(
      [&](const Channel& c, const Message& m) {
        Written w;
        w.topic = c.topic;
        w.channel_id = m.channel_id;
        w.sequence = m.sequence;
        w.log_time_ns = m.log_time_ns;
        w.publish_time_ns = m.publish_time_ns;
        w.data.assign(m.data.begin(), m.data.end());
        EXPECT_EQ(c.id, m.channel_id);
        out.messages.push_back(std::move(w));
        return true;
      },
      filter);
  return out;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace pogo::mcap::test
