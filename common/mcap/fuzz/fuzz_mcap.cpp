// libFuzzer entry point: the reader on any bytes, through open (summary or scan), every message in
// order, and filtered reads. When the reader built its own index by scanning, what it delivers must
// be exactly what it counted, in log-time order.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pogo/mcap/reader.hpp"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pogo::mcap;
  auto reader = Reader::from_bytes(std::vector<std::uint8_t>(data, data + size));
  if (!reader) {
    require(read_problem_of(reader.error()).has_value());
    return 0;
  }
  const FileInfo& info = reader->info();
  require(info.damage.has_value() == info.damage_problem.has_value());
  require(info.readable_bytes <= size);
  // A stop or a stepped-over chunk is damage; stepped-over chunks lie whole before where reading stopped.
  require(!info.scan_stop || info.damage);
  require(info.skipped_chunks.empty() || (info.damage && !info.complete));
  for (const auto& k : info.skipped_chunks) require(k.offset + k.length <= info.readable_bytes);

  std::uint64_t delivered = 0;
  std::uint64_t last = 0;
  bool ordered = true;
  std::uint64_t checksum = 0;
  const auto all = reader->for_each_message([&](const Channel& c, const Message& m) {
    require(c.id == m.channel_id);
    ordered = ordered && m.log_time_ns >= last;
    last = m.log_time_ns;
    for (const std::uint8_t b : m.data) checksum += b;  // touch every byte the span claims
    ++delivered;
    return true;
  });
  if (!all) require(read_problem_of(all.error()).has_value());
  if (!info.has_summary) {
    require(ordered);
    require(delivered == info.statistics.message_count);
  }

  // What the scan recovered reads back whole: the only damaged chunks are the ones it stepped over.
  const auto damaged = reader->damaged_chunks();
  if (!info.has_summary) require(damaged.size() == info.skipped_chunks.size());
  for (const auto& k : damaged) require(read_problem_of(k.error).has_value());

  MessageFilter filter;
  filter.start_ns = info.statistics.message_start_time + 1;
  filter.end_ns = info.statistics.message_end_time;
  if (!info.channels.empty()) filter.topics.insert(info.channels.begin()->second.topic);
  std::uint64_t filtered = 0;
  (void)reader->for_each_message([&](const Channel& c, const Message& m) {
    require(filter.topics.empty() || filter.topics.contains(c.topic));
    require(m.log_time_ns >= filter.start_ns && m.log_time_ns <= filter.end_ns);
    return ++filtered < 1000;
  }, filter);
  return checksum == 0xFFFFFFFFFFFFFFFFull ? 1 : 0;
}
