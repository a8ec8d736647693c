#pragma once
// Shared by the MCAP tests: a scratch folder, a recording generator that remembers what it wrote and
// in which chunk, and a reader that copies out what it delivers.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pogo/mcap/reader.hpp"
#include "pogo/mcap/writer.hpp"
#include "pogo/test_support/temp_dir.hpp"

namespace pogo::mcap::test {

struct Written {
  std::string topic;
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
  std::uint32_t chunk = 0;  ///< index of the chunk the writer put it in
  bool operator==(const Written& o) const {
    return topic == o.topic && channel_id == o.channel_id && sequence == o.sequence && log_time_ns == o.log_time_ns &&
           publish_time_ns == o.publish_time_ns && data == o.data;
  }
};

/// A folder of its own per test, removed afterwards.
using ScratchDir = pogo::test_support::TempDir;

struct Recording {
  std::vector<Written> messages;  ///< in the order written
  Statistics statistics;          ///< the writer's, after close
  std::uint64_t bytes = 0;
};

struct RecordingSpec {
  WriterOptions options;
  std::size_t messages = 1000;
  std::uint32_t seed = 1;
  std::uint64_t period_ns = 1'000'000;  ///< mean spacing of log times
  std::uint64_t jitter_ns = 0;          ///< log times out of order by up to this much
  bool with_metadata = true;
};

/// Five channels on four topics (two channels share a topic) over three schemas, random payloads of
/// 0..400 bytes (200 on average), sequences per channel, publish time before log time.
Recording write_recording(const std::string& path, const RecordingSpec& spec);

/// The messages in the order a reader must deliver them: by log time, equal times in written order.
std::vector<Written> in_log_time_order(std::vector<Written> messages);

/// Every message the reader delivers (copied), and the status it ended with.
struct ReadBack {
  std::vector<Written> messages;
  pogo::proto::Status status = pogo::proto::ok_status();
};
ReadBack read_all(const Reader& reader, const MessageFilter& filter = {});

std::vector<std::uint8_t> file_bytes(const std::string& path);

}  // namespace pogo::mcap::test
