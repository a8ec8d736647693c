#pragma once
// Deterministic re-simulation of a recorded run through a core built now. Every output sample names
// the input whose arrival made it (Provenance::trigger_stamp_ns, 0 for a watchdog output), its own
// stamp is the `now` its core was called with, and a command names the goal in force
// (goal_stamp_ns). So the core can be called exactly as the service called it, input by input, and
// with unchanged code and parameters it must give the recorded outputs bit for bit.
//
// A service restarted during the recording is a new core from the moment it started: `run_starts`
// gives when each run of the service began (ServiceStatus::started_ns, graph clock), and the outputs
// stamped from one start on are re-made by a fresh core. A restarted controller is offered the goal it
// restored from its goal store (a goal in force of origin kRestored), then the later ones. One process per
// service is assumed.
//
// Inputs are the decoded samples in recorded order. Pure: no files, no DDS, no clock.

#include <vector>

#include "pogo/estimator/params.hpp"
#include "pogo/controller/params.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/replay/comparison.hpp"

namespace pogo::replay {

/// pogo-estimator: each recorded state is re-made from the pose it names (on_pose), or by the
/// watchdog (tick) when it names none.
Comparison replay_estimator(const estimator::EstimatorParams& params, const std::vector<graph::MocapPose>& poses,
                            const std::vector<graph::VehicleState>& states, const std::vector<graph::StampNs>& run_starts = {});

/// pogo-controller: one controller per vehicle; `goals` are the goals in force the controller published
/// (pogo/goal, each one it accepted; its own, GoalOrigin::kSafety, it makes again itself). Before each recorded
/// command the controller's own clock measures (`clock`, pogo/clock/offset of pogo-controller) stamped no later than it,
/// the vehicle's telemetry stamped no later than the command on the controller's clock (the radio bridge's stamps moved
/// by its measured offset; the battery rules' input, which the service reads at every wake) and every goal in force
/// stamped no later than the command's goal are offered, then the command is re-made from the state it names
/// (on_state), or by the watchdog (tick). Telemetry is matched by stamp, not by arrival: a sample that reached the
/// service after the command it is stamped before can change a battery decision at its threshold by one command.
Comparison replay_controller(const controller::Params& params, const std::vector<graph::VehicleState>& states,
                             const std::vector<graph::Goal>& goals, const std::vector<graph::ControlCommand>& commands,
                             const std::vector<graph::StampNs>& run_starts = {},
                             const std::vector<graph::RadioTelemetry>& telemetry = {},
                             const std::vector<graph::ClockOffset>& clock = {});

}  // namespace pogo::replay
