#include "pogo/dds/deadline_monitor.hpp"

#include <stdexcept>
#include <string>

namespace pogo::dds {

DeadlineMonitor::DeadlineMonitor(std::int64_t period_ns) : period_ns_(period_ns) {
  if (period_ns < 0) throw std::invalid_argument("DeadlineMonitor: period_ns " + std::to_string(period_ns) + " is negative");
}

void DeadlineMonitor::settle(std::int64_t& due_ns, std::int64_t now_ns) {
  if (now_ns < due_ns) return;
  // Whole periods, not a loop: a reader asked after an hour of silence answers at once.
  const std::int64_t ended = 1 + (now_ns - due_ns) / period_ns_;
  misses_ += static_cast<std::uint64_t>(ended);
  due_ns += ended * period_ns_;
}

void DeadlineMonitor::on_sample(const Instance& instance, std::int64_t now_ns) {
  if (period_ns_ == 0) return;
  const auto [it, fresh] = due_ns_.try_emplace(instance, now_ns + period_ns_);
  if (fresh) return;
  settle(it->second, now_ns);
  it->second = now_ns + period_ns_;
}

std::uint64_t DeadlineMonitor::misses(std::int64_t now_ns) {
  for (auto& [instance, due] : due_ns_) settle(due, now_ns);
  return misses_;
}

}  // namespace pogo::dds
