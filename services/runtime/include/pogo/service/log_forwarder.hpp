#pragma once
// Every service's log lines at info and above on pogo/log, as well as on its stderr: what the live view's Log panel
// shows and a recording keeps. The spdlog sink only queues (any thread may log, a DDS listener's too, and writing
// there could re-enter the middleware); the service's own thread sends the queue at the end of each wake.
//
// Contract: the queue holds at most kMaxQueued lines; beyond, the oldest are dropped and counted, and the count goes
// with the next line sent (ServiceLog.dropped) and the numbers skip them (ServiceLog.serial), so a reader tells lines lost from lines never logged.

#include <spdlog/sinks/base_sink.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/participant.hpp"
#include "pogo/dds/raw_writer.hpp"
#include "pogo/msg/ServiceLogPubSubTypes.h"
#include "pogo/graph/samples.hpp"

namespace pogo::service {

/// One line as queued: the plain sample, stamped when it was logged.
class LogQueue {
 public:
  static constexpr std::size_t kMaxQueued = 256;
  static constexpr std::size_t kMaxText = 1023;  ///< ServiceLog.text is a string<1024>

  void push(std::int64_t stamp_ns, graph::LogSeverity severity, std::string_view text);
  /// The oldest queued lines, at most `most`, numbered; each carries the lines dropped before it so far.
  std::vector<graph::ServiceLog> take(const std::string& instance, const std::string& service,
                                      std::size_t most = kMaxQueued);

 private:
  struct Line {
    std::int64_t stamp_ns;
    graph::LogSeverity severity;
    std::string text;
  };
  std::mutex mutex_;
  std::deque<Line> lines_;
  std::uint64_t sequence_ = 0;
  std::uint64_t dropped_ = 0;
};

/// The severity of an spdlog level (trace and debug are not forwarded).
graph::LogSeverity severity_of(spdlog::level::level_enum level);

class LogForwarder {
 public:
  LogForwarder(std::string instance, std::string service) : instance_(std::move(instance)), service_(std::move(service)) {}
  /// The sink to add to the service's logger: it queues every line at info and above.
  std::shared_ptr<spdlog::sinks::sink> sink();
  /// From here on, queued lines are sent (raw: through a raw writer, for a participant that reads pogo/log raw).
  void open(dds::Participant& p, bool raw);
  /// Sends what was queued, at most kMaxPerSend lines (the rest wait for the next wake); returns how many lines the
  /// middleware refused.
  std::uint64_t send();
  /// No more lines a wake than the topic's writer history (the event profile's keep last 16): a burst of lines (a
  /// thousand clients connecting) that overran it made each write wait for acknowledgements, and the service stall.
  static constexpr std::size_t kMaxPerSend = 16;

 private:
  std::string instance_;
  std::string service_;
  std::shared_ptr<LogQueue> queue_ = std::make_shared<LogQueue>();
  std::unique_ptr<dds::RawWriter> raw_;
  std::unique_ptr<dds::Writer<msg::ServiceLogPubSubType>> typed_;
};

}  // namespace pogo::service
