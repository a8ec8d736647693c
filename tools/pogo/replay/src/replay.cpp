#include "pogo/replay/replay.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "pogo/estimator/estimator.hpp"
#include "pogo/controller/flight_controller.hpp"
#include "pogo/graph/service_names.hpp"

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

/// Which run of the service an output belongs to: the number of run starts at or before its stamp.
class RunOf {
 public:
  explicit RunOf(const std::vector<graph::StampNs>& starts) : starts_(starts) { std::sort(starts_.begin(), starts_.end()); }
  /// True when `stamp` is in a later run than the previous output's (never for the first output).
  bool restarts_at(graph::StampNs stamp) {
    const auto run = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), stamp) - starts_.begin());
    const bool restarted = current_ && run != *current_;
    current_ = run;
    return restarted;
  }
  /// When the current run began (the lowest stamp before the first start).
  graph::StampNs start() const {
    return current_ && *current_ > 0 ? starts_[*current_ - 1] : std::numeric_limits<graph::StampNs>::min();
  }

 private:
  std::vector<graph::StampNs> starts_;
  std::optional<std::size_t> current_;
};

/// The goals one vehicle's controller took, in recorded order: the goals in force it published (pogo/goal),
/// each one it accepted, so offering them again in order rebuilds its state.
class GoalFeed {
 public:
  void add(const graph::Goal* g) {
    if (g->origin != graph::GoalOrigin::kSafety) goals_.push_back(g);  // the controller makes its own again
  }
  /// A fresh controller (a restarted service) joins at `run_start`: it first took the goal it restored from
  /// its goal store (recorded as a goal in force of origin kRestored after the restart), or, when it restored
  /// none, the goals accepted from then on.
  void join(graph::StampNs run_start) {
    joined_at_ = run_start;
    // The earlier run stepped over the restored goals without taking them: look from the last one used.
    for (std::size_t i = restored_at_ ? *restored_at_ + 1 : 0; i < goals_.size(); ++i) {
      if (goals_[i]->origin == graph::GoalOrigin::kRestored) {
        next_ = i;
        restored_at_ = i;
        joined_at_.reset();
        break;
      }
    }
  }
  /// Offers every goal up to the one a command was made under (`goal_stamp_ns`, 0 for none yet).
  void offer_until(graph::StampNs goal_stamp_ns, controller::FlightController& c) {
    if (goal_stamp_ns == 0) return;
    if (joined_at_) {
      const graph::StampNs from = goal_stamp_ns < *joined_at_ ? goal_stamp_ns : *joined_at_;
      next_ = static_cast<std::size_t>(
          std::find_if(goals_.begin() + static_cast<std::ptrdiff_t>(next_), goals_.end(),
                       [&](const graph::Goal* g) { return g->stamp_ns >= from; }) -
          goals_.begin());
      joined_at_.reset();
    }
    for (; next_ < goals_.size() && goals_[next_]->stamp_ns <= goal_stamp_ns; ++next_) {
      // A restored goal belongs to the run that restored it, which joined at it; the run before never saw it.
      if (goals_[next_]->origin == graph::GoalOrigin::kRestored && restored_at_ != next_) continue;
      // Stamped by the controller when it came into force: the instant it arrived there.
      (void)c.on_goal(*goals_[next_], goals_[next_]->stamp_ns);
    }
  }

 private:
  std::vector<const graph::Goal*> goals_;
  std::size_t next_ = 0;
  std::optional<graph::StampNs> joined_at_;
  std::optional<std::size_t> restored_at_;
};

}  // namespace

Comparison replay_estimator(const estimator::EstimatorParams& params, const std::vector<graph::MocapPose>& poses,
                            const std::vector<graph::VehicleState>& states, const std::vector<graph::StampNs>& run_starts) {
  Comparison cmp;
  const auto pose_of = by_vehicle_and_stamp(poses);
  std::optional<estimator::Estimator> estimator(std::in_place, params);
  RunOf run(run_starts);
  for (const graph::VehicleState* rec : in_making_order(states)) {
    const graph::StampNs now = rec->time.stamp_ns;
    if (run.restarts_at(now)) {
      estimator.emplace(params);
      cmp.restarted(run.start());
    }
    if (rec->time.trigger_stamp_ns != 0) {
      const auto it = pose_of.find({rec->vehicle_id, rec->time.trigger_stamp_ns});
      if (it == pose_of.end()) {
        cmp.input_missing();
        continue;
      }
      cmp.compare(*rec, estimator->on_pose(*it->second, now));
      continue;
    }
    const auto made = estimator->tick(now);
    const auto it = std::find_if(made.begin(), made.end(), [&](const graph::VehicleState& s) { return s.vehicle_id == rec->vehicle_id; });
    if (it == made.end()) {
      cmp.output_missing();
    } else {
      cmp.compare(*rec, *it);
    }
  }
  return cmp;
}

Comparison replay_controller(const controller::Params& params, const std::vector<graph::VehicleState>& states,
                             const std::vector<graph::Goal>& goals, const std::vector<graph::ControlCommand>& commands,
                             const std::vector<graph::StampNs>& run_starts,
                             const std::vector<graph::RadioTelemetry>& telemetry,
                             const std::vector<graph::ClockOffset>& clock) {
  Comparison cmp;
  // The controller's own measures of the other clocks, as it published them (its clock): fed at the first command at or
  // after their stamp, as the service fed them to its cores at the wake it published them. A core made later (its
  // vehicle's first command) starts from the latest of its run.
  std::vector<const graph::ClockOffset*> offsets;
  for (const auto& o : clock) {
    if (o.service == graph::kControllerService) offsets.push_back(&o);
  }
  std::stable_sort(offsets.begin(), offsets.end(), [](const auto* a, const auto* b) { return a->stamp_ns < b->stamp_ns; });
  std::size_t next_offset = 0;
  std::map<std::string, graph::ClockOffset> latest_offset;
  const auto radio_offset_ns = [&] {
    const auto it = latest_offset.find(std::string(graph::kRadioBridgeService));
    return it == latest_offset.end() ? std::int64_t{0} : it->second.offset_ns;
  };
  const auto state_of = by_vehicle_and_stamp(states);
  std::map<graph::VehicleId, GoalFeed> feeds;
  for (const auto& g : goals) feeds[g.vehicle_id].add(&g);
  std::vector<const graph::RadioTelemetry*> readings;
  for (const auto& t : telemetry) readings.push_back(&t);
  std::stable_sort(readings.begin(), readings.end(), [](const auto* a, const auto* b) { return a->stamp_ns < b->stamp_ns; });
  std::size_t next_reading = 0;
  std::map<graph::VehicleId, controller::FlightController> controllers;
  RunOf run(run_starts);
  for (const graph::ControlCommand* rec : in_making_order(commands)) {
    const graph::StampNs now = rec->time.stamp_ns;
    if (run.restarts_at(now)) {
      controllers.clear();
      latest_offset.clear();
      for (auto& [id, feed] : feeds) feed.join(run.start());
      cmp.restarted(run.start());
    }
    const graph::VehicleId id = rec->vehicle_id;
    const auto controller_of = [&](graph::VehicleId v) -> controller::FlightController& {
      auto [it, made] = controllers.try_emplace(v, params, v);
      if (made) {
        for (const auto& [peer, o] : latest_offset) it->second.on_clock(o);
      }
      return it->second;
    };
    for (; next_offset < offsets.size() && offsets[next_offset]->stamp_ns <= now; ++next_offset) {
      const graph::ClockOffset& o = *offsets[next_offset];
      if (o.stamp_ns < run.start()) continue;  // measured by an earlier run of the service
      latest_offset[o.peer] = o;
      for (auto& [v, ctl] : controllers) ctl.on_clock(o);
    }
    controller::FlightController& c = controller_of(id);
    // Readings in the order they reached the controller: their stamps (the radio bridge's clock) brought onto its clock.
    for (; next_reading < readings.size() && readings[next_reading]->stamp_ns - radio_offset_ns() <= now; ++next_reading) {
      const graph::RadioTelemetry& t = *readings[next_reading];
      controller_of(t.vehicle_id).on_telemetry(t, now);
    }
    feeds[id].offer_until(rec->goal_stamp_ns, c);
    std::optional<graph::ControlCommand> made;
    if (rec->time.trigger_stamp_ns != 0) {
      const auto it = state_of.find({id, rec->time.trigger_stamp_ns});
      if (it == state_of.end()) {
        cmp.input_missing();
        continue;
      }
      made = c.on_state(*it->second, now);
    } else {
      made = c.tick(now);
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
