#include "pogo/flight/flight_session.hpp"

#include "seconds_text.hpp"

#include "pogo/graph/attitude.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/graph/goal_modes.hpp"
#include "pogo/graph/service_names.hpp"
#include "pogo/msg/convert.hpp"

namespace pogo::flight {
namespace {

constexpr double kGoalAnswerS = 5.0;
// Nothing of the vehicle this long: say where the tool looked (most graphs' first sample comes within 1-2 s).
constexpr double kNoGraphHintS = 3.0;
// Services heard but nothing of the vehicle this long: a graph's whole start (recorder, cores, then the poses) is over.
constexpr double kNoVehicleHintS = 10.0;
// Heartbeats come once a second: a service silent this much longer than the stall limit is dead or stalled.
constexpr double kHeartbeatMarginS = 1.5;
// Upright enough to take off: the body axis within 30 degrees of up.
constexpr double kMinUprightCos = 0.866;

}  // namespace

FlightSession::FlightSession(dds::Participant& p, const SessionOptions& o)
    : o_(o),
      participant_(p),
      own_inputs_(std::make_unique<ReaderInputs>(p)),
      inputs_(*own_inputs_),
      goals_(p, o.tool),
      stall_(o.stall_s, kHeartbeatMarginS) {}

FlightSession::FlightSession(dds::Participant& p, SessionInputs& inputs, const SessionOptions& o)
    : o_(o), participant_(p), inputs_(inputs), goals_(p, o.tool), stall_(o.stall_s, kHeartbeatMarginS) {}

void FlightSession::start() {
  // Auto: the emulator's truth when it comes, else what the vehicle reports. The truth comes from the emulator that
  // makes the poses, so once the vehicle's states flow, an emulator's truth follows within kChooseSourceS.
  const bool wants_truth = !o_.source || *o_.source == Source::kTruth;
  const bool wants_state = !o_.source || *o_.source == Source::kVehicle;
  std::optional<double> first_state_s;
  bool hinted = false;
  bool graph_heard = false;  // a service's heartbeat: a graph is there, starting or without this vehicle
  while (!feed_) {
    if (dds::Shutdown::requested()) throw FlightEnded("interrupted");
    if (elapsed() > o_.timeout_s) throw FlightEnded("no sample of vehicle " + std::to_string(o_.vehicle) + " within the timeout");
    // Said early, once, rather than only at the timeout: a graph on another domain, or a secured one, is invisible.
    // A graph whose services are heard is given longer: its pose stream starts after its cores (deploy/emulator.yaml).
    if (!hinted && elapsed() > (graph_heard ? kNoVehicleHintS : kNoGraphHintS)) {
      const std::string what = std::string(wants_state ? dds::kStateTopic.name : "") + (wants_state && wants_truth ? " or " : "") +
                               std::string(wants_truth ? dds::kTruthTopic.name : "");
      std::cerr << o_.tool + ": nothing of vehicle " + std::to_string(o_.vehicle) + " (" + what + ") after " +
                       seconds(graph_heard ? kNoVehicleHintS : kNoGraphHintS) + " s on " + participant_.reach() +
                       (graph_heard ? ": the graph's services are heard; is this vehicle in it (pogo fleet list, the launch file)?"
                                    : ": no service heard either; is the graph running (pogo launch)?") +
                       " Waiting up to the timeout\n";
      hinted = true;
    }
    const InputBatch b = inputs_.take(0.2);
    graph_heard = graph_heard || !b.status.empty();
    const auto mine = [&](const auto& m) { return m.vehicle_id() == o_.vehicle; };
    if (wants_truth && std::any_of(b.truth.begin(), b.truth.end(), mine)) {
      feed_.emplace(static_cast<graph::VehicleId>(o_.vehicle), Source::kTruth, o_.curve, o_.power);
      break;
    }
    if (wants_state && !first_state_s && std::any_of(b.states.begin(), b.states.end(), mine)) first_state_s = elapsed();
    if (first_state_s && (o_.source || elapsed() - *first_state_s > kChooseSourceS)) {
      feed_.emplace(static_cast<graph::VehicleId>(o_.vehicle), Source::kVehicle, o_.curve, o_.power);
    }
  }
  // One write per line: a fleet's sessions print from their own threads.
  std::cerr << o_.tool + ": vehicle " + std::to_string(o_.vehicle) + " seen through " + source_name(feed_->source()) + "\n";
  next();
  const double until = elapsed() + kTelemetryWaitS;
  while (!feed_->has_telemetry()) {
    if (elapsed() > until) {
      if (feed_->source() == Source::kVehicle) {
        throw FlightEnded("no telemetry of vehicle " + std::to_string(o_.vehicle) + " in " + seconds(kTelemetryWaitS) +
                          " s (pogo/radio/telemetry): its energy cannot be measured; is the radio bridge's telemetry on?");
      }
      std::cerr << o_.tool + ": vehicle " + std::to_string(o_.vehicle) + ": no telemetry: no battery readings, no energy from the motors\n";
      return;
    }
    next();
  }
}

FlightSample FlightSession::run_for(double duration_s) {
  FlightSample s = next();
  for (const double until = elapsed() + duration_s; elapsed() < until;) s = next();
  return s;
}

FlightSample FlightSession::settle_in_hover(const Eigen::Vector3d& goal_m) {
  goal(graph::GoalMode::kHover, goal_m);
  report::SettleDetector settle;
  for (FlightSample s = next(); !settle.update(s.t_s, s.r_m, s.v_mps, goal_m); s = next()) {
  }
  return next();
}

FlightSample FlightSession::bounce_from_first_drop(const Eigen::Vector3d& goal_m) {
  const int before = drops();
  goal(graph::GoalMode::kBounce, goal_m);
  FlightSample s = next();
  while (drops() == before) s = next();
  return s;
}

std::optional<report::LandingOutcome> FlightSession::land(const Eigen::Vector3d& at_m, double within_s) {
  goal(graph::GoalMode::kLand, at_m);
  const double until = elapsed() + within_s;
  report::LandingMeter meter;
  bool down = false;
  for (;;) {
    const FlightSample s = next();
    meter.add({s.t_s, s.r_m, s.v_mps, s.body_up, s.tilt_rate_radps, s.motors_off});
    // At rest (the fall onto its side, if any, over): the outcome. Down but never at rest in time: none.
    if (auto o = meter.outcome()) return o;
    down = down || (s.motors_off && (s.r_m.z() < 0.05 || s.v_mps.norm() < report::LandingMeter::kRestSpeedMps));
    if (elapsed() > until) {
      if (!down) throw FlightEnded("the vehicle did not land within " + seconds(within_s) + " s");
      return std::nullopt;  // down, but still moving (a lab's vehicle that rolls): nothing to report of its end
    }
  }
}

bool FlightSession::upright(const FlightSample& s) const {
  const auto state_up = feed_->state_body_up();
  return s.body_up >= kMinUprightCos && (!state_up || *state_up >= kMinUprightCos);
}

void FlightSession::make_ready(double wait_upright_s) {
  const FlightSample s = next();
  if (upright(s)) return;
  const double up = std::min(s.body_up, feed_->state_body_up().value_or(1.0));  // the worse of the truth and the states
  const double tilt_deg = graph::tilt_deg(up);
  // An emulator sets its vehicle upright when asked; in a lab none answers, and the operator must.
  msg::EmulatorControl c;
  c.vehicle_id(static_cast<std::uint16_t>(o_.vehicle));
  c.action(msg::EMULATOR_RESET);
  cli::EmulatorRequester emulator(participant_, o_.tool);
  const cli::RequestOutcome r = emulator.ask(c, feed_->source() == Source::kTruth ? kGoalAnswerS : 1.5);
  double until = elapsed() + 5.0;
  if (r.kind == cli::RequestOutcome::Kind::kAccepted) {
    std::cerr << o_.tool + ": vehicle " + std::to_string(o_.vehicle) + " was on its side (body axis " + seconds(tilt_deg) +
                     " deg from up): the emulator reset it\n";
  } else if (r.kind == cli::RequestOutcome::Kind::kNoAnswer && wait_upright_s > 0.0) {
    std::cerr << o_.tool << ": the vehicle is on its side (body axis " << seconds(tilt_deg) << " deg from up): set it upright on its "
              << "stick (waiting up to " << seconds(wait_upright_s) << " s)\n";
    until = elapsed() + wait_upright_s;
  } else {
    throw FlightEnded("the vehicle is on its side (body axis " + seconds(tilt_deg) + " deg from up) and " +
                      (r.kind == cli::RequestOutcome::Kind::kNoAnswer ? std::string("no emulator answered: set it upright")
                                                                      : r.describe("the emulator reset")));
  }
  while (!upright(next())) {
    if (elapsed() > until) {
      throw FlightEnded(next().body_up < kMinUprightCos ? "the vehicle is still on its side"
                                                        : "the vehicle is upright but its states still show it on its side");
    }
  }
}

void FlightSession::goal(graph::GoalMode mode, const Eigen::Vector3d& at_m) {
  graph::Goal g;
  g.vehicle_id = static_cast<graph::VehicleId>(o_.vehicle);
  g.stamp_ns = dds::graph_now_ns();
  g.position_m = at_m;
  g.mode = mode;
  // A landing's own stop may come before its answer: from the ask on, only an accepted hover or bounce expects flight.
  flight_expected_ = false;
  // The controller's telemetry may match a moment after ours: asked again for as long as the session waits for telemetry.
  const cli::RequestOutcome r = goals_.ask_when_ready(
      g, kGoalAnswerS, kTelemetryWaitS, [this](double s) { run_for(s); },
      [this](std::string reason) {
        // A wait the controller itself says will pass (no battery reading or clock offset yet): shown as a wait, so
        // the refusal's own wording ("take-off refused: ") does not read as a fault.
        if (constexpr std::string_view refused = "take-off refused: "; reason.starts_with(refused)) reason.erase(0, refused.size());
        std::cerr << o_.tool + ": vehicle " + std::to_string(o_.vehicle) + ": waiting for the controller to take the goal: " + reason + "\n";
      });
  if (r.kind != cli::RequestOutcome::Kind::kAccepted) {
    throw FlightEnded(r.describe(std::string(graph::goal_mode_name(mode)) + " goal for vehicle " + std::to_string(o_.vehicle)));
  }
  // An acceptance with a note (a take-off of a vehicle without a stand: its landing will end on its side).
  if (const std::string note = r.note(); !note.empty()) std::cerr << o_.tool + ": " + note + "\n";  // it names the vehicle
  ours_.insert(r.request_id);
  // From now on a stop the session did not ask for ends the flight, once the controller has flown the goal.
  flight_expected_ = mode == graph::GoalMode::kHover || mode == graph::GoalMode::kBounce;
  flown_ = false;
}

bool FlightSession::poll(double wait_s) {
  const InputBatch b = inputs_.take(wait_s);
  drain_side_topics(b);
  for (const auto& m : b.truth) {
    if (m.vehicle_id() != o_.vehicle) continue;
    const auto t = msg::from_msg(m);
    if (!t) continue;
    if (auto s = feed_->on_truth(*t)) {
      last_ = *s;
      have_ = true;
    }
  }
  for (const auto& m : b.states) {
    if (m.vehicle_id() != o_.vehicle) continue;
    const auto st = msg::from_msg(m);
    if (!st) continue;
    if (auto s = feed_->on_state(*st)) {
      last_ = *s;
      have_ = true;
    }
  }
  check_graph_alive(b);  // after the batch's samples: those that waited in the readers while the tool was away count
  return have_;
}

const FlightSample& FlightSession::next() {
  while (true) {
    if (dds::Shutdown::requested()) throw FlightEnded("interrupted");
    if (elapsed() > o_.timeout_s) throw FlightEnded("the flight took longer than " + seconds(o_.timeout_s) + " s");
    if (poll(0.2)) {
      have_ = false;
      return last_;
    }
  }
}

std::string FlightSession::land_after_failure(const FlightEnded& why) {
  if (taken_over_) return "the vehicle is left to the goal that took it over";
  if (why.graph() == FlightEnded::Graph::kDead) return "no landing asked for: the graph is not answering (its safety rules land the vehicle)";
  if (ours_.empty()) return "no goal was asked for: nothing to land";
  graph::Goal g;
  g.vehicle_id = static_cast<graph::VehicleId>(o_.vehicle);
  g.stamp_ns = dds::graph_now_ns();
  g.position_m = last_.r_m;
  g.mode = graph::GoalMode::kLand;
  try {
    const cli::RequestOutcome r = goals_.ask(g, kGoalAnswerS, true);
    return r.kind == cli::RequestOutcome::Kind::kAccepted ? "landing the vehicle (accepted by " + r.service + ")"
                                                        : r.describe("the landing after the failure");
  } catch (const std::exception& e) {
    return std::string("the landing after the failure could not be asked for: ") + e.what();
  }
}

void FlightSession::drain_side_topics(const InputBatch& b) {
  for (const auto& m : b.telemetry) {
    if (m.vehicle_id() != o_.vehicle) continue;
    if (const auto t = msg::from_msg(m); t && feed_) feed_->on_telemetry(*t);
  }
  for (const auto& c : b.commands) {
    if (c.vehicle_id() != o_.vehicle) continue;
    drops_.update(static_cast<control::Phase>(c.phase()));
    if (c.kind() == msg::COMMAND_FLY) flown_ = true;
    // The controller stops a vehicle on its own (latched) when a safe level runs out or the battery is critical; nothing
    // the session waits for (a drop, a settled hover) would come then.
    if (c.kind() == msg::COMMAND_STOP && flight_expected_ && flown_) {
      flight_expected_ = false;
      throw FlightEnded("the controller stopped vehicle " + std::to_string(o_.vehicle) + " in flight without being asked (motors "
                        "off, latched: a safe level that ran out, for stale or invalid states, or a critical battery; see its log)");
    }
  }
  for (const auto& s : b.radio) {
    if (s.vehicle_id() == o_.vehicle) latency_us_.insert(latency_us_.end(), s.latency_us().begin(), s.latency_us().end());
  }
  for (const auto& m : b.in_force) {
    if (m.vehicle_id() != o_.vehicle || ours_.empty() || ours_.count(m.request_id()) > 0) continue;
    const auto g = msg::from_msg(m);
    if (!g) continue;
    // A goal in force that is not the one we asked for: someone (or the controller itself) took the vehicle over.
    taken_over_ = true;
    if (g->origin == graph::GoalOrigin::kSafety) throw FlightEnded("the controller is landing the vehicle: " + g->requester);
    if (g->mode == graph::GoalMode::kEmergencyStop) throw FlightEnded("emergency stop by " + g->requester);
    if (g->origin == graph::GoalOrigin::kRequested) throw FlightEnded("another goal took the vehicle over: " + std::string(graph::goal_mode_name(g->mode)) + " from " + g->requester);
  }
}

void FlightSession::check_graph_alive(const InputBatch& b) {
  std::vector<std::string> heard;
  for (const auto& m : b.status) {
    // The recorder and the live view are not required: a full disk ends the recording, a viewer's stall its view, not
    // the flight. Each instance is watched (a fleet's second emulator, say), named by its service and, when they
    // differ, its process.
    const std::string service = m.service().to_string();
    if (service == graph::kRecorderService || service == graph::kFoxgloveBridgeService) continue;
    heard.push_back(m.instance().to_string() == m.service().to_string() ? m.service().to_string()
                                                                        : m.service().to_string() + " (" + m.instance().to_string() + ")");
  }
  const double now = elapsed();
  stall_.took(now, have_, heard);
  if (auto why = stall_.silent(now, feed_ ? source_name(feed_->source()) : "the vehicle")) throw FlightEnded(*why, FlightEnded::Graph::kDead);
}

}  // namespace pogo::flight
