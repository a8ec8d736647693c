// Writes MCAP files holding every topic of the graph, with pogo::mcap::Writer, and the values it
// published, for check_mcap.mjs to compare against what the reference reader decodes:
//
//   make_interop_mcap OUT_DIR   ->  OUT_DIR/interop_zstd.mcap, interop_lz4.mcap, interop_none.mcap,
//                                   OUT_DIR/expected.json (the same messages in all three)
//
// The samples are the generated topic types (idl_gen), filled with values that show a decoder's mistakes:
// negative numbers, 64-bit stamps beyond 2^53, non-zero enums, sequences of several elements, strings,
// doubles that need all 17 digits. Each is serialized by its generated PubSubType, the bytes DDS puts on
// the wire (encapsulation header included), which is what MCAP's "cdr" encoding holds. Small chunks, so
// channels span chunks; one log time out of order; one channel without messages; one Metadata record.

#include <array>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pogo/msg/CommandReplyPubSubTypes.h>
#include <pogo/msg/ControlCommandPubSubTypes.h>
#include <pogo/msg/EmulatorControlPubSubTypes.h>
#include <pogo/msg/EmulatorTruthPubSubTypes.h>
#include <pogo/msg/GoalPubSubTypes.h>
#include <pogo/msg/MocapPosePubSubTypes.h>
#include <pogo/msg/RadioLinkStatusPubSubTypes.h>
#include <pogo/msg/ServiceStatusPubSubTypes.h>
#include <pogo/msg/VehicleStatePubSubTypes.h>

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/mcap/writer.hpp"
#include "pogo/schemas/schemas.hpp"

namespace {

namespace msg = pogo::msg;

// ---- expected values: each setter records the value it returns, so a value is written down once ----

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_double(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // 17 significant digits: parses back to the same double
  return buf;
}

class JsonObject {
 public:
  std::uint16_t u16(std::string_view key, std::uint16_t v) {
    add(key, std::to_string(v));
    return v;
  }
  std::uint32_t u32(std::string_view key, std::uint32_t v) {
    add(key, std::to_string(v));
    return v;
  }
  // 64-bit integers as decimal strings: JSON numbers are exact only to 2^53.
  std::int64_t i64(std::string_view key, std::int64_t v) {
    add(key, json_string(std::to_string(v)));
    return v;
  }
  std::uint64_t u64(std::string_view key, std::uint64_t v) {
    add(key, json_string(std::to_string(v)));
    return v;
  }
  double f64(std::string_view key, double v) {
    add(key, json_double(v));
    return v;
  }
  bool boolean(std::string_view key, bool v) {
    add(key, v ? "true" : "false");
    return v;
  }
  std::string str(std::string_view key, std::string v) {
    add(key, json_string(v));
    return v;
  }
  template <std::size_t N>
  std::array<double, N> f64_array(std::string_view key, std::array<double, N> v) {
    add(key, list(v, json_double));
    return v;
  }
  std::vector<std::uint32_t> u32_sequence(std::string_view key, std::vector<std::uint32_t> v) {
    add(key, list(v, [](std::uint32_t x) { return std::to_string(x); }));
    return v;
  }
  /// A member of struct type: `make` fills it and records its members in a nested object.
  template <class Make>
  auto nested(std::string_view key, Make make) {
    JsonObject inner;
    auto value = make(inner);
    add(key, inner.text());
    return value;
  }
  std::string text() const { return "{" + body_ + "}"; }

 private:
  void add(std::string_view key, const std::string& value) {
    if (!body_.empty()) body_ += ", ";
    body_ += json_string(key) + ": " + value;
  }
  template <class Range, class Format>
  static std::string list(const Range& values, Format format) {
    std::string out = "[";
    for (const auto& x : values) out += (out.size() > 1 ? ", " : "") + format(x);
    return out + "]";
  }
  std::string body_;
};

// ---- one distinctive sample of each type for round k ----

constexpr std::int64_t kStamp0 = 1'750'000'000'123'456'789;  // > 2^53: a double would lose the last digits

msg::Vector3 vector3(JsonObject& j, double x, double y, double z) {
  msg::Vector3 v;
  v.x(j.f64("x", x));
  v.y(j.f64("y", y));
  v.z(j.f64("z", z));
  return v;
}

msg::Quaternion quaternion(JsonObject& j, int k) {
  msg::Quaternion q;
  q.x(j.f64("x", -0.12345678901234567 * k));
  q.y(j.f64("y", 0.1));
  q.z(j.f64("z", -0.7071067811865476));
  q.w(j.f64("w", 0.7071067811865475));
  return q;
}

msg::Provenance provenance(JsonObject& j, int k) {
  msg::Provenance p;
  p.stamp_ns(j.i64("stamp_ns", kStamp0 + 16'666'667LL * k));
  p.mocap_stamp_ns(j.i64("mocap_stamp_ns", -9'000'000'000'000'000'007LL + k));
  p.mocap_frame(j.u32("mocap_frame", 4'000'000'000U + static_cast<std::uint32_t>(k)));
  p.trigger_stamp_ns(j.i64("trigger_stamp_ns", kStamp0 - 1 - k));
  return p;
}

msg::MocapPose mocap_pose(JsonObject& j, int k) {
  msg::MocapPose m;
  m.vehicle_id(j.u16("vehicle_id", static_cast<std::uint16_t>(65'000 + k)));
  m.time(j.nested("time", [&](JsonObject& o) { return provenance(o, k); }));
  m.position_m(j.nested("position_m", [&](JsonObject& o) { return vector3(o, -1.5 - k, 2.0 / 3.0, 1e-300); }));
  m.attitude(j.nested("attitude", [&](JsonObject& o) { return quaternion(o, k); }));
  m.mean_error_m(j.f64("mean_error_m", 0.000123456789));
  m.tracking_valid(j.boolean("tracking_valid", k % 2 == 0));
  return m;
}

msg::VehicleState vehicle_state(JsonObject& j, int k) {
  msg::VehicleState s;
  s.vehicle_id(j.u16("vehicle_id", static_cast<std::uint16_t>(3 + k)));
  s.time(j.nested("time", [&](JsonObject& o) { return provenance(o, k + 1); }));
  s.position_m(j.nested("position_m", [&](JsonObject& o) { return vector3(o, 0.1 * k, -0.2, 0.3); }));
  s.velocity_mps(j.nested("velocity_mps", [&](JsonObject& o) { return vector3(o, -2.5, 1e10, -1e-10); }));
  s.attitude(j.nested("attitude", [&](JsonObject& o) { return quaternion(o, k + 2); }));
  s.angular_velocity_radps(
      j.nested("angular_velocity_radps", [&](JsonObject& o) { return vector3(o, 3.141592653589793, -k, 0.5); }));
  s.validity(static_cast<msg::StateValidity>(j.u32("validity", msg::STATE_PREDICTING + (k % 2))));
  return s;
}

msg::ControlCommand control_command(JsonObject& j, int k) {
  msg::ControlCommand c;
  c.vehicle_id(j.u16("vehicle_id", 1));
  c.time(j.nested("time", [&](JsonObject& o) { return provenance(o, k + 2); }));
  c.kind(static_cast<msg::CommandKind>(j.u32("kind", msg::COMMAND_EMERGENCY_STOP - (k % 3))));
  c.thrust_n(j.f64("thrust_n", 0.3434 + k));
  c.roll_rad(j.f64("roll_rad", -0.05));
  c.pitch_rad(j.f64("pitch_rad", 0.025 * k));
  c.yaw_rad(j.f64("yaw_rad", -3.1));
  c.yaw_rate_radps(j.f64("yaw_rate_radps", -0.0));
  c.phase(static_cast<msg::BhcPhase>(j.u32("phase", msg::PHASE_ASCEND - static_cast<std::uint32_t>(k % 4))));
  c.goal_stamp_ns(j.i64("goal_stamp_ns", -1 - k));
  return c;
}

msg::Goal goal(JsonObject& j, int k) {
  msg::Goal g;
  g.vehicle_id(j.u16("vehicle_id", static_cast<std::uint16_t>(2 + k)));
  g.stamp_ns(j.i64("stamp_ns", kStamp0 + k));
  g.x_m(j.f64("x_m", -0.75));
  g.y_m(j.f64("y_m", 0.125 * k));
  g.z_m(j.f64("z_m", 0.3));
  g.yaw_rad(j.f64("yaw_rad", 1.5707963267948966));
  g.mode(static_cast<msg::GoalMode>(j.u32("mode", msg::GOAL_BOUNCE + static_cast<std::uint32_t>(k % 3))));
  g.request_id(j.u64("request_id", 18'446'744'073'709'551'615ULL - static_cast<std::uint64_t>(k)));
  g.requester(j.str("requester", "pogo goal (pid " + std::to_string(4000 + k) + " on lab-pc)"));
  g.origin(static_cast<msg::GoalOrigin>(j.u32("origin", static_cast<std::uint32_t>(k % 2))));
  return g;
}

msg::CommandReply command_reply(JsonObject& j, int k) {
  msg::CommandReply r;
  r.request_id(j.u64("request_id", 9'000'000'000'000'000'000ULL + static_cast<std::uint64_t>(k)));
  r.stamp_ns(j.i64("stamp_ns", kStamp0 + 5 * k));
  r.service(j.str("service", k % 2 == 0 ? "pogo-controller" : "pogo-emulator"));
  r.vehicle_id(j.u16("vehicle_id", static_cast<std::uint16_t>(65535 - k)));
  r.outcome(static_cast<msg::ReplyOutcome>(j.u32("outcome", static_cast<std::uint32_t>(k % 2))));
  r.reason(j.str("reason", k % 2 == 0 ? "" : "goal z 100 m is above limits.goal_max_m 2.5 m"));
  return r;
}

msg::RadioLinkStatus radio_link_status(JsonObject& j, int k) {
  msg::RadioLinkStatus r;
  r.vehicle_id(j.u16("vehicle_id", 1));
  r.stamp_ns(j.i64("stamp_ns", kStamp0 + 1'000'000'000LL * k));
  r.uri(j.str("uri", "radio://0/80/2M/E7E7E7E7E" + std::to_string(k) + " \"quoted\" back\\slash"));
  r.sent(j.u64("sent", 18'446'744'073'709'551'615ULL - k));  // UINT64_MAX: beyond int64 and 2^53
  r.acked(j.u64("acked", 9'007'199'254'740'993ULL));          // 2^53 + 1
  r.retries(j.u64("retries", 0));
  r.lost(j.u64("lost", 42 + k));
  r.received(j.u64("received", 1'234'567'890'123ULL));
  r.link_lost(j.boolean("link_lost", k == 1));
  r.command_age_s(j.f64("command_age_s", -1.0));
  r.stop_setpoints(j.u64("stop_setpoints", 7));
  std::vector<std::uint32_t> latency;
  for (int i = 0; i < 5 + k; ++i) latency.push_back(4'294'967'295U - static_cast<std::uint32_t>(i * 1000 + k));
  r.latency_us(j.u32_sequence("latency_us", latency));
  return r;
}

msg::EmulatorTruth emulator_truth(JsonObject& j, int k) {
  msg::EmulatorTruth t;
  t.vehicle_id(j.u16("vehicle_id", static_cast<std::uint16_t>(10 + k)));
  t.stamp_ns(j.i64("stamp_ns", -kStamp0 - k));
  t.position_m(j.nested("position_m", [&](JsonObject& o) { return vector3(o, 1.0 / 7.0, -1.0 / 9.0, 0.0); }));
  t.velocity_mps(j.nested("velocity_mps", [&](JsonObject& o) { return vector3(o, -k, 5e-324, 1.7976931348623157e308); }));
  t.attitude(j.nested("attitude", [&](JsonObject& o) { return quaternion(o, -k); }));
  t.angular_velocity_radps(j.nested("angular_velocity_radps", [&](JsonObject& o) { return vector3(o, 0.25, 0.5, -k); }));
  t.contact(j.boolean("contact", k % 2 == 1));
  t.spring_length_m(j.f64("spring_length_m", 0.071));
  t.spring_force_n(j.f64("spring_force_n", -12.5 * k));
  t.rotor_force_n(j.f64_array<4>("rotor_force_n", {0.1, -0.2, 0.30000000000000004, 0.4 + k}));
  t.energy_sum_ns(j.f64("energy_sum_ns", 8.0970000000000013));
  t.energy_norm_ns(j.f64("energy_norm_ns", 5.73));
  t.touchdowns(j.u32("touchdowns", 4'294'967'295U - static_cast<std::uint32_t>(k)));
  return t;
}

msg::EmulatorControl emulator_control(JsonObject& j, int k) {
  msg::EmulatorControl c;
  c.vehicle_id(j.u16("vehicle_id", 0));
  c.stamp_ns(j.i64("stamp_ns", kStamp0 + 3 * k));
  c.action(static_cast<msg::EmulatorAction>(j.u32("action", msg::EMULATOR_RESUME_MOCAP - static_cast<std::uint32_t>(k % 4))));
  c.delta_v_mps(j.f64_array<3>("delta_v_mps", {-0.5, 0.25 * k, 1e-3}));
  c.delta_w_radps(j.f64_array<3>("delta_w_radps", {10.0, -20.0 - k, 0.1}));
  c.request_id(j.u64("request_id", 77ULL * static_cast<std::uint64_t>(k + 1)));
  c.requester(j.str("requester", "pogo emulator (pid 77)"));
  return c;
}

msg::ServiceStatus service_status(JsonObject& j, int k) {
  msg::ServiceStatus s;
  s.service(j.str("service", k % 2 == 0 ? "pogo-estimator" : "pogo-radio-bridge"));
  s.stamp_ns(j.i64("stamp_ns", kStamp0 + 1'000'000'000LL * k));
  s.started_ns(j.i64("started_ns", kStamp0 - 7'000'000'001LL));
  s.heartbeat(j.u64("heartbeat", 12'345'678'901'234'567'890ULL + k));
  s.trigger_rate_hz(j.f64("trigger_rate_hz", 59.999999999999993));
  s.samples_in(j.u64("samples_in", 1000 + k));
  s.samples_out(j.u64("samples_out", 999));
  s.deadline_misses(j.u64("deadline_misses", 3));
  s.rejected(j.u64("rejected", 2));
  s.errors(j.u64("errors", 1));
  s.write_failures(j.u64("write_failures", 4 + static_cast<std::uint64_t>(k)));
  s.last_error(j.str("last_error", k == 0 ? "" : "pose rejected: non-finite position (vehicle 3), ünïcödé"));
  return s;
}

// ---- the topics: each with its type, its sample maker and the CDR bytes of a sample ----

struct TopicSource {
  pogo::dds::TopicInfo topic;
  std::string pubsub_type_name;
  std::function<std::vector<std::uint8_t>(JsonObject&, int)> sample_cdr;
};

template <class PubSubType, class Make>
TopicSource source(const pogo::dds::TopicInfo& topic, Make make) {
  return {topic, PubSubType().getName(), [make](JsonObject& j, int k) {
            auto bytes = pogo::dds::encode_cdr<PubSubType>(make(j, k));
            if (bytes.empty()) throw std::runtime_error(std::string(PubSubType().getName()) + ": serialize failed");
            return bytes;
          }};
}

std::vector<TopicSource> all_sources() {
  std::vector<TopicSource> s{
      source<msg::MocapPosePubSubType>(pogo::dds::kPoseTopic, mocap_pose),
      source<msg::VehicleStatePubSubType>(pogo::dds::kStateTopic, vehicle_state),
      source<msg::ControlCommandPubSubType>(pogo::dds::kCommandTopic, control_command),
      source<msg::GoalPubSubType>(pogo::dds::kGoalTopic, goal),
      source<msg::GoalPubSubType>(pogo::dds::kGoalRequestTopic, goal),
      source<msg::RadioLinkStatusPubSubType>(pogo::dds::kRadioStatusTopic, radio_link_status),
      source<msg::EmulatorTruthPubSubType>(pogo::dds::kTruthTopic, emulator_truth),
      source<msg::EmulatorControlPubSubType>(pogo::dds::kEmulatorControlTopic, emulator_control),
      source<msg::ServiceStatusPubSubType>(pogo::dds::kStatusTopic, service_status),
      source<msg::CommandReplyPubSubType>(pogo::dds::kReplyTopic, command_reply),
  };
  // Every topic of the table, with the type the table names.
  if (s.size() != pogo::dds::kAllTopics.size()) throw std::logic_error("make_interop_mcap: a topic of kAllTopics is missing");
  for (const auto& t : s) {
    if (t.pubsub_type_name != t.topic.type) {
      throw std::logic_error("make_interop_mcap: " + std::string(t.topic.name) + " is " + std::string(t.topic.type) +
                             " in the topic table, " + t.pubsub_type_name + " here");
    }
  }
  return s;
}

template <class T>
T must(pogo::proto::Result<T> r, const std::string& what) {
  if (!r) throw std::runtime_error(what + ": " + r.error().message);
  return std::move(r).value();
}

constexpr int kRounds = 4;

/// Writes one file; returns the expected JSON entries (the same for every compression).
std::vector<std::string> write_file(const std::filesystem::path& path, pogo::mcap::Compression compression,
                                    const std::vector<TopicSource>& sources) {
  pogo::mcap::WriterOptions options;
  options.compression = compression;
  options.chunk_size_bytes = 1500;  // several chunks; channels defined in one chunk carry messages in later ones
  auto writer = must(pogo::mcap::Writer::open(path.string(), options), path.string());

  std::map<std::string, std::uint16_t> schema_ids;
  std::vector<std::uint16_t> channels;
  for (const auto& s : sources) {
    const std::string type{s.topic.type};
    if (!schema_ids.count(type)) {
      const auto* schema = pogo::schemas::find(type);
      if (schema == nullptr) throw std::runtime_error("no embedded schema for " + type);
      schema_ids[type] = must(writer.add_schema(type, "omgidl", schema->idl_text), "add_schema " + type);
    }
    channels.push_back(must(writer.add_channel(schema_ids[type], std::string(s.topic.name), "cdr",
                                               {{"qos_profile", std::string(s.topic.profile)}}),
                            "add_channel " + std::string(s.topic.name)));
  }
  must(writer.add_channel(schema_ids.at("pogo::msg::MocapPose"), "pogo/interop/silent", "cdr"), "add_channel silent");
  must(writer.add_metadata("pogo_interop", {{"generator", "make_interop_mcap"}, {"rounds", std::to_string(kRounds)}}),
       "add_metadata");

  std::vector<std::string> expected;
  for (int k = 0; k < kRounds; ++k) {
    for (std::size_t t = 0; t < sources.size(); ++t) {
      JsonObject value;
      const auto bytes = sources[t].sample_cdr(value, k);
      auto log_ns = static_cast<std::uint64_t>(kStamp0 + 16'666'667LL * k + 1000LL * static_cast<long long>(t));
      if (k == 2 && t == sources.size() - 1) log_ns = static_cast<std::uint64_t>(kStamp0 - 5);  // out of order
      const std::uint64_t publish_ns = log_ns - 250'000 - t;
      const auto sequence = static_cast<std::uint32_t>(1 + k);
      must(writer.write(channels[t], sequence, log_ns, publish_ns, bytes), "write");
      expected.push_back("{\"topic\": " + json_string(sources[t].topic.name) + ", \"log_time\": \"" +
                         std::to_string(log_ns) + "\", \"publish_time\": \"" + std::to_string(publish_ns) +
                         "\", \"sequence\": " + std::to_string(sequence) + ", \"value\": " + value.text() + "}");
    }
  }
  must(writer.close(), "close " + path.string());
  return expected;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_interop_mcap OUT_DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    const auto sources = all_sources();
    std::vector<std::string> expected;
    for (const auto& [name, compression] : {std::pair{"interop_zstd.mcap", pogo::mcap::Compression::kZstd},
                                            std::pair{"interop_lz4.mcap", pogo::mcap::Compression::kLz4},
                                            std::pair{"interop_none.mcap", pogo::mcap::Compression::kNone}}) {
      expected = write_file(dir / name, compression, sources);
      std::cout << (dir / name).string() << "\n";
    }
    std::ofstream out(dir / "expected.json");
    out << "[\n";
    for (std::size_t i = 0; i < expected.size(); ++i) out << "  " << expected[i] << (i + 1 < expected.size() ? ",\n" : "\n");
    out << "]\n";
    if (!out.flush()) throw std::runtime_error("cannot write " + (dir / "expected.json").string());
  } catch (const std::exception& e) {
    std::cerr << "make_interop_mcap: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
