#pragma once
// Where a flight session's samples come from. One vehicle's tool reads the topics itself (ReaderInputs); a fleet's
// tool reads each topic once and hands every vehicle's session its own samples (fleet_inputs.hpp), so flying 50
// vehicles costs one set of readers, not 50 that each take every vehicle's samples.

#include <memory>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"

namespace pogo::flight {

/// What came since the last take. The session keeps only its vehicle's samples (and every service's heartbeat).
struct InputBatch {
  std::vector<msg::EmulatorTruth> truth;
  std::vector<msg::VehicleState> states;
  std::vector<msg::RadioTelemetry> telemetry;
  std::vector<msg::ControlCommand> commands;
  std::vector<msg::RadioLinkStatus> radio;
  std::vector<msg::ServiceStatus> status;
  std::vector<msg::Goal> in_force;
};

class SessionInputs {
 public:
  virtual ~SessionInputs() = default;
  /// Waits up to wait_s for a truth sample or a state, then hands over everything that came.
  virtual InputBatch take(double wait_s) = 0;
};

/// The topics read by this process's own readers. Truths, states, telemetry and commands come from the services' frame
/// topics (pogo/emulator/frame, pogo/state/frame, pogo/radio/frame, pogo/command/frame: one sample per wake of the
/// emulator, the estimator, the radio bridge and the controller, whatever the fleet), unpacked: at 100 vehicles the
/// per-vehicle topics were 28,000 samples a second into this process. The telemetry frames are read with the
/// recorder's deep history: the energy from the motors' PWM needs every sample.
class ReaderInputs final : public SessionInputs {
 public:
  explicit ReaderInputs(dds::Participant& p);
  InputBatch take(double wait_s) override;

 private:
  dds::Reader<msg::TruthFramePubSubType> truth_;
  dds::Reader<msg::StateFramePubSubType> states_;
  dds::Reader<msg::TelemetryFramePubSubType> telemetry_;
  dds::Reader<msg::CommandFramePubSubType> commands_;
  dds::Reader<msg::RadioLinkStatusPubSubType> radio_;
  dds::Reader<msg::ServiceStatusPubSubType> status_;
  dds::Reader<msg::GoalPubSubType> in_force_;
  dds::Trigger trigger_;
};

}  // namespace pogo::flight
