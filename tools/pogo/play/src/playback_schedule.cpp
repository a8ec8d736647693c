#include "pogo/play/playback_schedule.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pogo/graph/stamps.hpp"

namespace pogo::play {
namespace {

std::string seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

std::uint64_t offset_ns(double s) { return static_cast<std::uint64_t>(graph::to_ns(s)); }

}  // namespace

void PlaybackOptions::validate() const {
  if (!(rate > 0.0) || !std::isfinite(rate)) throw std::invalid_argument("--rate: must be a positive number, got " + seconds(rate));
  if (start_s && (!(*start_s >= 0.0) || !std::isfinite(*start_s))) {
    throw std::invalid_argument("--start: must be a non-negative number of seconds, got " + seconds(*start_s));
  }
  if (end_s && (!(*end_s >= 0.0) || !std::isfinite(*end_s))) {
    throw std::invalid_argument("--end: must be a non-negative number of seconds, got " + seconds(*end_s));
  }
  if (start_s && end_s && *end_s < *start_s) {
    throw std::invalid_argument("--end: " + seconds(*end_s) + " s is before --start " + seconds(*start_s) + " s");
  }
}

PlayWindow play_window(std::uint64_t first_log_ns, std::uint64_t last_log_ns, const PlaybackOptions& options) {
  options.validate();
  if (last_log_ns < first_log_ns) throw std::invalid_argument("recording: last message logged before the first");
  const std::uint64_t duration_ns = last_log_ns - first_log_ns;
  PlayWindow w{first_log_ns, last_log_ns};
  if (options.start_s) {
    const std::uint64_t start = offset_ns(*options.start_s);
    if (start > duration_ns) {
      throw std::invalid_argument("--start: " + seconds(*options.start_s) + " s is after the recording's end (" +
                                  seconds(static_cast<double>(duration_ns) * 1e-9) + " s)");
    }
    w.start_ns = first_log_ns + start;
  }
  if (options.end_s) w.end_ns = first_log_ns + std::min(duration_ns, offset_ns(*options.end_s));
  if (w.end_ns < w.start_ns) throw std::invalid_argument("--end: the window ends before it starts");
  if (options.loop && w.span_ns() == 0) {
    throw std::invalid_argument("--loop: the window spans no time to repeat (one instant of the recording)");
  }
  return w;
}

Schedule::Schedule(PlayWindow window, double rate, std::int64_t start_instant_ns)
    : window_(window), rate_(rate), start_instant_ns_(start_instant_ns) {
  PlaybackOptions{rate, false, std::nullopt, std::nullopt}.validate();
}

std::int64_t Schedule::pass_start_ns(std::uint64_t pass) const {
  return start_instant_ns_ + std::llround(static_cast<double>(pass) * static_cast<double>(window_.span_ns()) / rate_);
}

std::int64_t Schedule::due_ns(std::uint64_t log_time_ns, std::uint64_t pass) const {
  // Signed: a message before the window (the caller should not ask) is due before the pass starts.
  const double since_start_ns = static_cast<double>(static_cast<std::int64_t>(log_time_ns - window_.start_ns));
  return pass_start_ns(pass) + std::llround(since_start_ns / rate_);
}

}  // namespace pogo::play
