// Messages in log_time order across chunks that may overlap in time: chunks are opened in order of
// their earliest log_time, and a message is delivered once no unopened chunk can hold an earlier one.
// Only the chunks that overlap the delivery point are held in memory.

#include <algorithm>
#include <optional>
#include <queue>

#include "chunk_read.hpp"
#include "file_read.hpp"
#include "read_error.hpp"
#include "record_codec.hpp"

namespace pogo::mcap::detail {

namespace {

using pogo::proto::Status;

struct Pending {
  std::uint64_t log_time;
  std::uint64_t record_offset;  // of the chunk (or the loose message) in the file: file order
  std::uint64_t inner_offset;   // of the message inside the chunk
  Message message;
  const Channel* channel;
  std::size_t slot;  // the buffer holding the message data
};

struct Later {
  bool operator()(const Pending& a, const Pending& b) const {
    if (a.log_time != b.log_time) return a.log_time > b.log_time;
    if (a.record_offset != b.record_offset) return a.record_offset > b.record_offset;
    return a.inner_offset > b.inner_offset;
  }
};

constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);

struct Slot {
  std::vector<std::uint8_t> buffer;
  std::size_t pending = 0;
};

class Delivery {
 public:
  Delivery(std::span<const std::uint8_t> bytes, const std::string& file, const FileInfo& info,
           const MessageFilter& filter)
      : bytes_(bytes), file_(file), info_(info), filter_(filter) {}

  Status run(const std::vector<std::uint64_t>& loose, const std::function<bool(const Channel&, const Message&)>& visit,
             std::vector<DamagedChunk>* damaged);

 private:
  const Channel* channel(std::uint16_t id) const {
    if (auto it = info_.channels.find(id); it != info_.channels.end()) return &it->second;
    if (auto it = extra_channels_.find(id); it != extra_channels_.end()) return &it->second;
    return nullptr;
  }
  bool wanted(const Channel& c, std::uint64_t log_time) const {
    return log_time >= filter_.start_ns && log_time <= filter_.end_ns &&
           (filter_.topics.empty() || filter_.topics.contains(c.topic));
  }
  bool chunk_may_hold_wanted(const ChunkIndex& c) const;
  Status load(const ChunkIndex& c);
  /// How many messages per channel the MessageIndex records of chunk `c` list.
  std::map<std::uint16_t, std::uint64_t> indexed_messages(const ChunkIndex& c) const;
  std::size_t take_slot();

  std::span<const std::uint8_t> bytes_;
  const std::string& file_;
  const FileInfo& info_;
  const MessageFilter& filter_;
  std::map<std::uint16_t, Channel> extra_channels_;  // defined only inside chunks (not in the summary)
  std::priority_queue<Pending, std::vector<Pending>, Later> heap_;
  std::vector<Slot> slots_;
  std::vector<std::size_t> free_slots_;
};

bool Delivery::chunk_may_hold_wanted(const ChunkIndex& c) const {
  if (c.message_end_time < filter_.start_ns || c.message_start_time > filter_.end_ns) return false;
  if (filter_.topics.empty() || c.message_index_offsets.empty()) return true;
  return std::any_of(c.message_index_offsets.begin(), c.message_index_offsets.end(), [&](const auto& entry) {
    const Channel* ch = channel(entry.first);
    return ch == nullptr || filter_.topics.contains(ch->topic);
  });
}

std::size_t Delivery::take_slot() {
  if (!free_slots_.empty()) {
    const std::size_t s = free_slots_.back();
    free_slots_.pop_back();
    return s;
  }
  slots_.emplace_back();
  return slots_.size() - 1;
}

Status Delivery::load(const ChunkIndex& c) {
  auto record = record_at_offset(bytes_.first(std::min<std::uint64_t>(bytes_.size(), c.chunk_start_offset + c.chunk_length)),
                                 c.chunk_start_offset, file_, "the indexed chunk");
  if (!record || record->opcode != static_cast<std::uint8_t>(Opcode::kChunk)) {
    return read_error(ReadProblem::kBadRecord, file_,
                      "the ChunkIndex for byte " + std::to_string(c.chunk_start_offset) + " points at no Chunk record");
  }
  const std::size_t slot = take_slot();
  auto records = open_chunk(*record, file_, slots_[slot].buffer);
  if (!records) {
    free_slots_.push_back(slot);
    return records.error();
  }
  // Held back until the whole chunk has checked out: a damaged chunk delivers nothing.
  std::vector<Pending> found;
  auto s = for_each_chunk_record(*records, c.chunk_start_offset, file_, [&](const RecordView& rec) -> Status {
    if (rec.opcode == static_cast<std::uint8_t>(Opcode::kChannel)) {
      // The first definition wins (the specification requires repeats to be identical), so a pointer
      // held by a pending message never sees its channel change.
      if (auto ch = decode_channel(rec.body); ch && !info_.channels.contains(ch->id)) {
        extra_channels_.try_emplace(ch->id, std::move(*ch));
      }
      return pogo::proto::ok_status();
    }
    if (rec.opcode != static_cast<std::uint8_t>(Opcode::kMessage)) return pogo::proto::ok_status();
    const auto m = decode_message(rec.body);
    const Channel* ch = m ? channel(m->channel_id) : nullptr;
    if (ch == nullptr) {
      return read_error(ReadProblem::kBadRecord, file_,
                        record_at("Chunk", c.chunk_start_offset) + ": " + (m ? "Message on an unknown channel" : "malformed Message") +
                            " at offset " + std::to_string(rec.offset));
    }
    if (wanted(*ch, m->log_time_ns)) found.push_back(Pending{m->log_time_ns, c.chunk_start_offset, rec.offset, *m, ch, slot});
    return pogo::proto::ok_status();
  });
  if (s) {
    for (auto& p : found) heap_.push(std::move(p));
    slots_[slot].pending = found.size();
  }
  if (slots_[slot].pending == 0) free_slots_.push_back(slot);
  return s;
}

std::map<std::uint16_t, std::uint64_t> Delivery::indexed_messages(const ChunkIndex& c) const {
  std::map<std::uint16_t, std::uint64_t> out;
  for (const auto& [channel, offset] : c.message_index_offsets) {
    const auto r = record_at_offset(bytes_, offset, file_, "the file");
    const auto head = r && r->opcode == static_cast<std::uint8_t>(Opcode::kMessageIndex) ? decode_message_index_head(r->body)
                                                                                          : std::nullopt;
    if (head && head->channel_id == channel) out[channel] += head->entries;
  }
  return out;
}

Status Delivery::run(const std::vector<std::uint64_t>& loose,
                     const std::function<bool(const Channel&, const Message&)>& visit, std::vector<DamagedChunk>* damaged) {
  for (const std::uint64_t offset : loose) {
    auto r = record_at_offset(bytes_, offset, file_, "the file");
    const auto m = r ? decode_message(r->body) : std::nullopt;
    const Channel* ch = m ? channel(m->channel_id) : nullptr;
    if (ch != nullptr && wanted(*ch, m->log_time_ns)) heap_.push(Pending{m->log_time_ns, offset, 0, *m, ch, kNoSlot});
  }
  std::vector<const ChunkIndex*> chunks;
  for (const auto& c : info_.chunk_indexes) {
    if (chunk_may_hold_wanted(c)) chunks.push_back(&c);
  }
  std::stable_sort(chunks.begin(), chunks.end(), [](const ChunkIndex* a, const ChunkIndex* b) {
    return a->message_start_time < b->message_start_time;
  });

  std::optional<pogo::proto::Error> first_failure;  // of a chunk the index points at: left out, reported at the end
  std::size_t next = 0;
  while (true) {
    while (next < chunks.size() && (heap_.empty() || chunks[next]->message_start_time <= heap_.top().log_time)) {
      if (auto s = load(*chunks[next]); !s) {
        if (!first_failure) first_failure = s.error();
        const ChunkIndex& c = *chunks[next];
        if (damaged) damaged->push_back(DamagedChunk{c.chunk_start_offset, c.chunk_length, s.error(), indexed_messages(c)});
      }
      ++next;
    }
    if (heap_.empty()) break;
    const Pending p = heap_.top();
    heap_.pop();
    if (!visit(*p.channel, p.message)) return pogo::proto::ok_status();
    if (p.slot != kNoSlot && --slots_[p.slot].pending == 0) free_slots_.push_back(p.slot);
  }
  if (info_.damage) return *info_.damage;
  if (first_failure) return *first_failure;
  return pogo::proto::ok_status();
}

}  // namespace

pogo::proto::Status deliver_messages(std::span<const std::uint8_t> bytes, const std::string& file,
                                     const FileInfo& info, const std::vector<std::uint64_t>& loose_messages,
                                     const MessageFilter& filter,
                                     const std::function<bool(const Channel&, const Message&)>& visit,
                                     std::vector<DamagedChunk>* damaged) {
  Delivery d(bytes, file, info, filter);
  return d.run(loose_messages, visit, damaged);
}

}  // namespace pogo::mcap::detail
