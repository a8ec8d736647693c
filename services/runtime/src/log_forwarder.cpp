#include "pogo/service/log_forwarder.hpp"

#include <algorithm>
#include <iterator>

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/key_layouts.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/msg/convert.hpp"

namespace pogo::service {
namespace {

class QueueSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit QueueSink(std::shared_ptr<LogQueue> queue) : queue_(std::move(queue)) {}

 protected:
  void sink_it_(const spdlog::details::log_msg& m) override {
    if (m.level < spdlog::level::info || m.level == spdlog::level::off) return;
    queue_->push(dds::graph_now_ns(), severity_of(m.level), std::string_view(m.payload.data(), m.payload.size()));
  }
  void flush_() override {}

 private:
  std::shared_ptr<LogQueue> queue_;
};

// Cut at a character's start, not inside a UTF-8 sequence (a reader decodes the string as UTF-8).
std::string_view cut(std::string_view text, std::size_t max) {
  if (text.size() <= max) return text;
  std::size_t n = max;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n);
}

}  // namespace

graph::LogSeverity severity_of(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::warn: return graph::LogSeverity::kWarning;
    case spdlog::level::err: return graph::LogSeverity::kError;
    case spdlog::level::critical: return graph::LogSeverity::kCritical;
    case spdlog::level::info: return graph::LogSeverity::kInfo;
    default: return graph::LogSeverity::kDebug;
  }
}

void LogQueue::push(std::int64_t stamp_ns, graph::LogSeverity severity, std::string_view text) {
  std::lock_guard lock(mutex_);
  if (lines_.size() == kMaxQueued) {
    lines_.pop_front();
    ++dropped_;
    ++sequence_;  // the dropped line had its number: the gap in the sequence is the loss
  }
  lines_.push_back({stamp_ns, severity, std::string(cut(text, kMaxText))});
}

std::vector<graph::ServiceLog> LogQueue::take(const std::string& instance, const std::string& service, std::size_t most) {
  std::deque<Line> lines;
  std::uint64_t first = 0, dropped = 0;
  {
    std::lock_guard lock(mutex_);
    const auto n = static_cast<std::ptrdiff_t>(std::min(most, lines_.size()));
    lines.assign(std::make_move_iterator(lines_.begin()), std::make_move_iterator(lines_.begin() + n));
    lines_.erase(lines_.begin(), lines_.begin() + n);
    first = sequence_;
    sequence_ += lines.size();
    dropped = dropped_;
  }
  std::vector<graph::ServiceLog> out;
  out.reserve(lines.size());
  for (auto& l : lines) {
    graph::ServiceLog s;
    s.instance = instance;
    s.service = service;
    s.stamp_ns = l.stamp_ns;
    s.severity = l.severity;
    s.serial = ++first;
    s.dropped = dropped;
    s.text = std::move(l.text);
    out.push_back(std::move(s));
  }
  return out;
}

std::shared_ptr<spdlog::sinks::sink> LogForwarder::sink() { return std::make_shared<QueueSink>(queue_); }

void LogForwarder::open(dds::Participant& p, bool raw) {
  if (!raw) {
    typed_ = std::make_unique<dds::Writer<msg::ServiceLogPubSubType>>(p, dds::kLogTopic);
    return;
  }
  const auto key = dds::key_layout_of(dds::kLogTopic.type);
  if (!key) throw std::logic_error("no key layout for " + std::string(dds::kLogTopic.type));
  raw_ = std::make_unique<dds::RawWriter>(p, std::string(dds::kLogTopic.name), std::string(dds::kLogTopic.type), *key,
                                          std::string(dds::kLogTopic.profile));
}

std::uint64_t LogForwarder::send() {
  if (!typed_ && !raw_) return 0;
  std::uint64_t refused = 0;
  for (const auto& line : queue_->take(instance_, service_, kMaxPerSend)) {
    const auto m = msg::to_msg(line);
    const bool ok = typed_ ? typed_->write(m) : raw_->write(dds::encode_cdr<msg::ServiceLogPubSubType>(m));
    refused += ok ? 0 : 1;
  }
  return refused;
}

}  // namespace pogo::service
