#pragma once
// The report of `pogo info FILE`, like `mcap info`: header, time range, compression per kind, chunks,
// messages, and per channel its topic, count, rate, schema and encodings; metadata names. For a cut or
// damaged file it leads with what was recovered and what stopped the reader.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pogo/mcap/reader.hpp"

namespace pogo::cli {

struct InfoInput {
  std::string path;
  pogo::mcap::FileInfo info;
  /// What reading the whole file found (pogo info --verify, Reader::verify): the damaged chunks and the first record
  /// out of place; nullopt when not verified.
  std::optional<pogo::mcap::Reader::Verification> verification;
};

/// 0 for an intact file (and, if verified, every chunk and every record's length checked out), 1 otherwise.
int info_exit_code(const InfoInput& in);

/// One line: "complete (summary intact)", or "summary missing: recovered N messages in K chunks up to
/// byte B of S[, stepping over D damaged chunks (...)]; then: <problem>".
std::string info_status_line(const InfoInput& in);

/// The damaged chunks known: those --verify found, else those the scan stepped over.
const std::vector<pogo::mcap::DamagedChunk>& damaged_chunks(const InfoInput& in);

/// Messages in those chunks, as their MessageIndex records count them.
std::uint64_t indexed_messages_lost(const std::vector<pogo::mcap::DamagedChunk>& chunks);

std::string format_info_text(const InfoInput& in);
nlohmann::ordered_json info_json(const InfoInput& in);

/// "2023-11-14T22:13:20.123456789Z" (UTC) from ns since the Unix epoch.
std::string format_utc_ns(std::uint64_t ns);
/// "512 B", "1.50 KiB", "21.96 MiB", ...
std::string format_bytes(std::uint64_t bytes);

}  // namespace pogo::cli
