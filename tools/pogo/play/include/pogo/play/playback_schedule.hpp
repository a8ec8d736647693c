#pragma once
// When each recorded message is due during playback. Pure: the caller reads the clock and hands in the
// instant playback starts; everything here follows from recorded log times and the options.
//
// The window [--start, --end] (seconds from the recording's first message) plays from the start
// instant on, stretched by 1 / rate: a message logged at t is due at start_instant + (t - window start)
// / rate. With --loop, pass k starts where pass k-1's window ended (k times the window's span later),
// as ros2 bag play --loop does.

#include <cstdint>
#include <optional>

namespace pogo::play {

struct PlaybackOptions {
  double rate = 1.0;             ///< > 0; 2 plays twice as fast
  bool loop = false;
  std::optional<double> start_s;  ///< seconds from the recording's first message; none: from the first
  std::optional<double> end_s;    ///< seconds from the recording's first message; none: to the last

  /// Throws std::invalid_argument naming the option (--rate, --start, --end) when one is out of range.
  void validate() const;
};

/// Log times (ns, inclusive) of the part of the recording that plays.
struct PlayWindow {
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = 0;
  std::uint64_t span_ns() const { return end_ns - start_ns; }
  bool contains(std::uint64_t log_time_ns) const { return log_time_ns >= start_ns && log_time_ns <= end_ns; }
};

/// The window for a recording whose messages span [first_log_ns, last_log_ns]; --end past the last
/// message ends at the last one. Throws std::invalid_argument (naming --start / --end / --loop) when the
/// window is empty (start after the recording or after end) or, with --loop, has no span to repeat.
PlayWindow play_window(std::uint64_t first_log_ns, std::uint64_t last_log_ns, const PlaybackOptions& options);

class Schedule {
 public:
  /// `start_instant_ns`: the caller's clock when the window's start is due. Throws std::invalid_argument
  /// for an invalid rate.
  Schedule(PlayWindow window, double rate, std::int64_t start_instant_ns);

  /// Due instant of a message logged at `log_time_ns` (inside the window) in pass `pass` (0, 1, ...).
  std::int64_t due_ns(std::uint64_t log_time_ns, std::uint64_t pass = 0) const;
  /// When pass `pass` starts (its window start is due); pass + 1's start is this pass's end.
  std::int64_t pass_start_ns(std::uint64_t pass) const;

  const PlayWindow& window() const { return window_; }

 private:
  PlayWindow window_;
  double rate_;
  std::int64_t start_instant_ns_;
};

}  // namespace pogo::play
