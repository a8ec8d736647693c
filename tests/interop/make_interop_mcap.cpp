// Writes MCAP files holding every topic of the graph, with pogo::mcap::Writer, and the values it
// published, for check_mcap.mjs to compare against what the reference reader decodes:
//
//   make_interop_mcap OUT_DIR   ->  OUT_DIR/interop_zstd.mcap, interop_lz4.mcap, interop_none.mcap,
//                                   OUT_DIR/expected.json (the same messages in all three)
//
// The samples are the generated examples of every topic type of the table (pogo/msg/examples.hpp, generated from
// idl/), filled with values that show a decoder's mistakes: negative numbers, 64-bit stamps beyond 2^53, non-zero
// enums, sequences of several elements, strings, doubles that need all 17 digits. Each is serialized by its
// generated PubSubType, the bytes DDS puts on the wire (encapsulation header included), which is what MCAP's
// "cdr" encoding holds. Small chunks, so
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

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/msg/examples.hpp"
#include "pogo/mcap/writer.hpp"
#include "pogo/schemas/schemas.hpp"

namespace {

namespace msg = pogo::msg;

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


constexpr std::int64_t kStamp0 = 1'750'000'000'123'456'789;  // > 2^53: a double would lose the last digits

// ---- the topics of the table: each with its type, the CDR bytes of round k's sample and its reference JSON ----

struct TopicSource {
  pogo::dds::TopicInfo topic;
  std::function<std::vector<std::uint8_t>(int)> sample_cdr;
  std::function<std::string(int)> sample_json;
};

std::vector<TopicSource> all_sources() {
  std::vector<TopicSource> s;
  pogo::dds::for_each_topic([&](const auto& topic) {
    using PubSubType = typename std::decay_t<decltype(topic)>::pubsub_type;
    using Sample = typename PubSubType::type;
    s.push_back({topic,
                 [](int k) {
                   auto bytes = pogo::dds::encode_cdr<PubSubType>(msg::example<Sample>(k));
                   if (bytes.empty()) throw std::runtime_error(std::string(PubSubType().getName()) + ": serialize failed");
                   return bytes;
                 },
                 [](int k) { return msg::reference_json(msg::example<Sample>(k)); }});
  });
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
      const auto bytes = sources[t].sample_cdr(k);
      auto log_ns = static_cast<std::uint64_t>(kStamp0 + 16'666'667LL * k + 1000LL * static_cast<long long>(t));
      if (k == 2 && t == sources.size() - 1) log_ns = static_cast<std::uint64_t>(kStamp0 - 5);  // out of order
      const std::uint64_t publish_ns = log_ns - 250'000 - t;
      const auto sequence = static_cast<std::uint32_t>(1 + k);
      must(writer.write(channels[t], sequence, log_ns, publish_ns, bytes), "write");
      expected.push_back("{\"topic\": " + json_string(sources[t].topic.name) + ", \"log_time\": \"" +
                         std::to_string(log_ns) + "\", \"publish_time\": \"" + std::to_string(publish_ns) +
                         "\", \"sequence\": " + std::to_string(sequence) + ", \"value\": " + sources[t].sample_json(k) + "}");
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
