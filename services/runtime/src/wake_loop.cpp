#include "pogo/service/wake_loop.hpp"

#include "pogo/dds/graph_clock.hpp"
#include "pogo/service/log_forwarder.hpp"

namespace pogo::service {

std::vector<graph::ClockOffset> begin_wake(ServiceContext& ctx, std::int64_t now_ns) { return ctx.clock.take(now_ns, ctx.status); }

void end_wake(ServiceContext& ctx, std::int64_t now_ns) {
  ctx.status.maybe_publish(now_ns);
  if (ctx.logs != nullptr) ctx.status.write_failures += ctx.logs->send();
}

bool run_wakes(ServiceContext& ctx, dds::Trigger& trigger, const WakeLoop& loop) {
  Wake w;
  while ((w.why = trigger.wait(loop.timeout_s())) != dds::Trigger::Wake::kShutdown) {
    w.now_ns = dds::graph_now_ns();
    w.offsets = begin_wake(ctx, w.now_ns);
    const bool go_on = loop.on_wake(w);
    if (loop.deadline_misses) ctx.status.deadline_misses = loop.deadline_misses();
    end_wake(ctx, w.now_ns);
    if (!go_on) return false;
  }
  return true;
}

}  // namespace pogo::service
