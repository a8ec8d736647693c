#pragma once
// The two ways open() learns a file (the summary, or a scan of the data section) and the ordered
// delivery of messages that for_each_message performs.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pogo/mcap/reader.hpp"

namespace pogo::mcap::detail {

/// Fills `info` from the Footer and the summary when both are intact (has_summary, complete); otherwise
/// leaves `info` untouched and returns why the summary cannot be used. A MetadataIndex that points at no
/// Metadata record (as @mcap/core 2.2 writes in unchunked files) does not spoil the summary: it sets
/// `metadata_incomplete` and the caller finds the metadata by scanning.
std::optional<pogo::proto::Error> read_summary(std::span<const std::uint8_t> bytes, const std::string& file,
                                               FileInfo& info, bool& metadata_incomplete);

/// Scans the data section from the start, keeping everything up to the first damage (recorded in
/// info.damage). `summary_problem` is why the summary was not used; a damaged summary counts as damage
/// even when the data section is intact. Messages found outside chunks are listed in `loose_messages`
/// (offsets of their records).
void scan_file(std::span<const std::uint8_t> bytes, const std::string& file,
               const std::optional<pogo::proto::Error>& summary_problem, FileInfo& info,
               std::vector<std::uint64_t>& loose_messages);

/// Walks every record from the Header to the Footer as a scan does, for what an indexed read steps over: the first
/// record that does not fit the file, a data section that does not end at `summary_start` (when not 0), or a data
/// section that does not match DataEnd's CRC. Damaged chunks the walk can step over are left to damaged_chunks.
std::optional<pogo::proto::Error> check_layout(std::span<const std::uint8_t> bytes, const std::string& file,
                                               std::uint64_t summary_start);

/// for_each_message over the chunks of info.chunk_indexes and the loose messages; the chunks found
/// damaged (and left out) are added to `damaged` when it is given.
pogo::proto::Status deliver_messages(std::span<const std::uint8_t> bytes, const std::string& file,
                                     const FileInfo& info, const std::vector<std::uint64_t>& loose_messages,
                                     const MessageFilter& filter,
                                     const std::function<bool(const Channel&, const Message&)>& visit,
                                     std::vector<DamagedChunk>* damaged = nullptr);

}  // namespace pogo::mcap::detail
