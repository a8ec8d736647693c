#include "pogo/replay/replay.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <utility>

#include "pogo/estimation/estimator.hpp"
#include "pogo/flight_control/flight_controller.hpp"

namespace pogo::replay {

namespace {

using Key = std::pair<graph::VehicleId, graph::StampNs>;

template <class Sample>
std::map<Key, const Sample*> by_vehicle_and_stamp(const std::vector<Sample>& samples) {
  std::map<Key, const Sample*> out;
  for (const auto& s : samples) out.emplace(Key{s.vehicle_id, s.time.stamp_ns}, &s);
  return out;
}

// The order the service made them in: by stamp (its clock), ties (one watchdog pass over several
// vehicles) by vehicle id as the cores iterate, then recorded order.
template <class Sample>
std::vector<const Sample*> in_making_order(const std::vector<Sample>& samples) {
  std::vector<const Sample*> out;
  for (const auto& s : samples) out.push_back(&s);
  std::stable_sort(out.begin(), out.end(), [](const Sample* a, const Sample* b) {
    return std::tie(a->time.stamp_ns, a->vehicle_id) < std::tie(b->time.stamp_ns, b->vehicle_id);
  });
  return out;
}

}  // namespace

Comparison replay_estimator(const estimation::EstimatorParams& params, const std::vector<graph::Pose>& poses,
                            const std::vector<graph::State>& states) {
  Comparison cmp;
  const auto pose_of = by_vehicle_and_stamp(poses);
  estimation::Estimator estimator(params);
  for (const graph::State* rec : in_making_order(states)) {
    const graph::StampNs now = rec->time.stamp_ns;
    if (rec->time.trigger_stamp_ns != 0) {
      const auto it = pose_of.find({rec->vehicle_id, rec->time.trigger_stamp_ns});
      if (it == pose_of.end()) {
        cmp.input_missing();
        continue;
      }
      cmp.compare(*rec, estimator.on_pose(*it->second, now));
      continue;
    }
    const auto made = estimator.tick(now);
    const auto it = std::find_if(made.begin(), made.end(), [&](const graph::State& s) { return s.vehicle_id == rec->vehicle_id; });
    if (it == made.end()) {
      cmp.output_missing();
    } else {
      cmp.compare(*rec, *it);
    }
  }
  return cmp;
}

Comparison replay_controller(const flight_control::Params& params, const std::vector<graph::State>& states,
                             const std::vector<graph::Goal>& goals, const std::vector<graph::Command>& commands) {
  Comparison cmp;
  const auto state_of = by_vehicle_and_stamp(states);
  std::map<graph::VehicleId, std::deque<const graph::Goal*>> pending;
  for (const auto& g : goals) pending[g.vehicle_id].push_back(&g);
  std::map<graph::VehicleId, flight_control::FlightController> controllers;
  for (const graph::Command* rec : in_making_order(commands)) {
    const graph::VehicleId id = rec->vehicle_id;
    auto c = controllers.try_emplace(id, params, id).first;
    auto& queue = pending[id];
    while (!queue.empty() && rec->goal_stamp_ns != 0 && queue.front()->stamp_ns <= rec->goal_stamp_ns) {
      c->second.on_goal(*queue.front());
      queue.pop_front();
    }
    const graph::StampNs now = rec->time.stamp_ns;
    std::optional<graph::Command> made;
    if (rec->time.trigger_stamp_ns != 0) {
      const auto it = state_of.find({id, rec->time.trigger_stamp_ns});
      if (it == state_of.end()) {
        cmp.input_missing();
        continue;
      }
      made = c->second.on_state(*it->second, now);
    } else {
      made = c->second.tick(now);
    }
    if (made) {
      cmp.compare(*rec, *made);
    } else {
      cmp.output_missing();
    }
  }
  return cmp;
}

}  // namespace pogo::replay
