// pogo-estimator: per vehicle, a Kalman filter from pogo/mocap/pose to pogo/state.
// Trigger: pogo/mocap/pose; the watchdog timeout lets the core predict, then invalidate, vehicles
// whose poses stopped coming.
#include <algorithm>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/estimation/estimator.hpp"
#include "pogo/estimation/params.hpp"
#include "pogo/msg/MocapPosePubSubTypes.h"
#include "pogo/msg/VehicleStatePubSubTypes.h"
#include "pogo/service/convert.hpp"
#include "pogo/service/service.hpp"
#include "pogo/graph/service_names.hpp"

namespace {

namespace dds = pogo::dds;

// Silent vehicles are looked for, and re-reported, at this period. The watchdog waits exactly until the
// next look is due rather than waking on a short fixed period: every wake costs the host a context switch
// and a few system calls (under the loopback guard's strace, each one a stop) while poses are flowing.
constexpr std::int64_t kSilentReportNs = 20'000'000;
constexpr std::int64_t kMinWaitNs = 1'000'000;

int run(pogo::service::ServiceContext& ctx) {
  pogo::config::Section root = ctx.params.root();
  const auto params = pogo::estimation::load_estimator_params(root.section("estimator"));
  root.finish();
  pogo::estimation::Estimator estimator(params);
  dds::Reader<pogo::msg::MocapPosePubSubType> poses(ctx.participant, std::string(dds::kPoseTopic.name),
                                                    std::string(dds::kPoseTopic.profile));
  dds::Writer<pogo::msg::VehicleStatePubSubType> states(ctx.participant, std::string(dds::kStateTopic.name),
                                                        std::string(dds::kStateTopic.profile));
  const auto publish = [&](const pogo::graph::State& s) {
    if (states.write(pogo::service::to_msg(s))) ++ctx.status.samples_out;
  };
  dds::Trigger trigger;
  trigger.attach(poses.data_condition());
  std::int64_t last_silent_ns = dds::graph_now_ns();
  const auto until_next_look_s = [&] {
    // Clamped: a step of the graph clock (CLOCK_REALTIME) never stretches the watchdog.
    const std::int64_t wait_ns = std::clamp(last_silent_ns + kSilentReportNs - dds::graph_now_ns(), kMinWaitNs, kSilentReportNs);
    return static_cast<double>(wait_ns) * 1e-9;
  };
  while (trigger.wait(until_next_look_s()) != dds::Trigger::Wake::kShutdown) {
    for (const auto& m : poses.take_all()) {
      ++ctx.status.samples_in;
      const auto p = pogo::service::from_msg(m);
      if (!p) {
        ++ctx.status.rejected;
        continue;
      }
      publish(estimator.on_pose(*p, dds::graph_now_ns()));
    }
    const auto now = dds::graph_now_ns();
    if (now - last_silent_ns >= kSilentReportNs) {
      for (const auto& s : estimator.tick(now)) publish(s);
      last_silent_ns = now;
    }
    ctx.status.deadline_misses = poses.deadline_misses();
    ctx.status.maybe_publish(now);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return pogo::service::service_main(
      argc, argv, {std::string(pogo::graph::kEstimatorService), "Kalman filter: pogo/mocap/pose to pogo/state", "estimator.yaml", {}, run});
}
