#pragma once
// `pogo play`'s machinery: an MCAP recording republished on its topics with the recorded timing, by raw
// writers (the types come from the recording's schemas, not from this build). The schedule is the pure
// Schedule; this part owns the clock (CLOCK_MONOTONIC, absolute sleeps) and the DDS participant.

#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pogo/play/playback_schedule.hpp"
#include "pogo/dds/participant.hpp"
#include "pogo/play/timing_stats.hpp"

namespace pogo::play {

struct PlayerConfig {
  std::string file;
  PlaybackOptions playback;
  std::vector<std::string> topics;  ///< --topics: exact names or globs; empty: all
  std::vector<std::string> remaps;  ///< --remap FROM=TO
  double wait_s = 0.0;              ///< discovery time before the first message
  bool recorded_stamps = false;     ///< source timestamp = the recorded publish time (else the write's now)
  /// SCHED_FIFO priority of the playing thread (1-99; 0: the normal scheduler). On a busy host the
  /// normal scheduler makes wake-ups milliseconds late; the middleware's threads keep their policy.
  int realtime_priority = 0;
  /// How long before each message the playing thread stops sleeping and busy-waits (0 to 50 ms): a
  /// thread woken from sleep on a host whose idle CPUs wake slowly (a VM) is late by up to
  /// milliseconds, one that spins is not; the cost is up to this much CPU per message.
  std::int64_t spin_ns = 1'000'000;
  pogo::dds::DdsConfig dds = pogo::dds::tool_config("tool-play");
};

struct PlayReport {
  std::uint64_t played = 0;                         ///< samples written
  std::map<std::string, std::uint64_t> per_topic;   ///< by the topic written to (after --remap)
  std::uint64_t failures = 0;                       ///< samples the writer refused
  std::uint64_t passes = 0;                         ///< passes begun (1 without --loop)
  double duration_s = 0.0;                          ///< from the start instant to the last write
  TimingSummary timing;                             ///< publish instant minus due instant
  bool interrupted = false;                         ///< shutdown (SIGINT, SIGTERM) stopped it
  /// Damage the file showed only while playing, behind an intact summary: the damaged chunk was left
  /// out, every other message played (damage found at open is a warning).
  std::optional<std::string> read_error;
};

/// Plays `config.file` until done, or until pogo::dds::Shutdown is requested (install it first). Warnings
/// and progress go to `log`. Throws std::invalid_argument for bad options or a selected channel that
/// cannot be played (no omgidl schema, not cdr, an unsupported key), std::runtime_error when the file
/// cannot be opened.
PlayReport play(const PlayerConfig& config, std::ostream& log);

/// One line: messages played, per-topic counts, timing error p50 / p99 / max in us.
std::string summary_line(const PlayReport& report);

}  // namespace pogo::play
