#pragma once
// The recorder's core: serialized DDS samples in, MCAP files out. One Schema (omgidl) per type and
// one Channel (cdr) per topic, created when a topic's first sample arrives; a new file when the
// split size or duration is reached (every file is complete on its own: schemas, channels and
// metadata are written again). Pure: times arrive with the samples and with tick(); no DDS.
//
// File names: <base>.mcap, or <base>_0.mcap, <base>_1.mcap, ... when splitting is on (as rosbag2 does).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pogo/mcap/records.hpp"
#include "pogo/mcap/writer.hpp"
#include "pogo/protocols/result.hpp"
#include "pogo/recorder/params.hpp"
#include "pogo/recorder/topic_filter.hpp"

namespace pogo::recorder {

/// The self-contained IDL text of a type, or nullopt when it is not known (the topic is then
/// recorded without a schema: its bytes are kept, but tools cannot decode them).
using SchemaLookup = std::function<std::optional<std::string_view>(std::string_view type_name)>;

struct TopicCount {
  std::string type_name;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
};

class Recording {
 public:
  /// Opens the first file. Throws std::invalid_argument for bad params, std::runtime_error when the
  /// file cannot be created.
  Recording(const RecordingParams& params, std::filesystem::path base, SchemaLookup schemas,
            std::vector<mcap::Metadata> metadata, std::string library);

  bool wants(std::string_view topic) const { return filter_.matches(topic); }

  /// Appends one sample. Times are graph-clock ns; negative ones are clamped to 0 (MCAP times are unsigned).
  proto::Status record(std::string_view topic, std::string_view type_name, std::span<const std::uint8_t> cdr,
                       std::int64_t publish_ns, std::int64_t receive_ns);

  /// The periodic call: closes a chunk older than chunk_duration_s and splits by duration.
  proto::Status tick(std::int64_t now_ns);

  /// Closes the current file properly. Idempotent.
  proto::Status close();

  const std::vector<std::filesystem::path>& files() const { return files_; }
  const std::map<std::string, TopicCount>& topics() const { return topics_; }
  std::uint64_t messages() const { return messages_; }
  std::uint64_t schemaless_samples() const { return schemaless_; }

 private:
  proto::Status open_next();
  proto::Status split_if_due(std::uint64_t now_ns);
  proto::Result<std::uint16_t> channel_for(std::string_view topic, std::string_view type_name);

  RecordingParams params_;
  std::filesystem::path base_;
  SchemaLookup schemas_;
  std::vector<mcap::Metadata> metadata_;
  std::string library_;
  TopicFilter filter_;

  std::optional<mcap::Writer> writer_;
  std::optional<std::uint64_t> file_first_ns_;
  std::map<std::string, std::uint16_t, std::less<>> schema_ids_;   // of the current file, by type
  std::map<std::string, std::uint16_t, std::less<>> channel_ids_;  // of the current file, by topic
  std::map<std::string, std::uint32_t, std::less<>> sequences_;    // per topic, across files
  std::map<std::string, TopicCount> topics_;
  std::vector<std::filesystem::path> files_;
  std::uint64_t messages_ = 0;
  std::uint64_t schemaless_ = 0;
  bool closed_ = false;
};

}  // namespace pogo::recorder
