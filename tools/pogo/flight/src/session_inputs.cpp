#include "pogo/flight/session_inputs.hpp"

#include "pogo/dds/frame_topics.hpp"

namespace pogo::flight {

ReaderInputs::ReaderInputs(dds::Participant& p)
    : truth_(p, dds::kTruthTopic),
      states_(p, dds::kStateFrameTopic),
      telemetry_(p, dds::kRadioTelemetryTopic),
      commands_(p, dds::kCommandFrameTopic),
      radio_(p, dds::kRadioStatusTopic),
      status_(p, dds::kStatusTopic),
      in_force_(p, dds::kGoalTopic) {
  trigger_.attach(truth_.data_condition());
  trigger_.attach(states_.data_condition());
}

InputBatch ReaderInputs::take(double wait_s) {
  trigger_.wait(wait_s);
  InputBatch b;
  b.truth = truth_.take_all();
  dds::unpack_frames<msg::VehicleStatePubSubType>(states_.take_all(), b.states);
  b.telemetry = telemetry_.take_all();
  dds::unpack_frames<msg::ControlCommandPubSubType>(commands_.take_all(), b.commands);
  b.radio = radio_.take_all();
  b.status = status_.take_all();
  b.in_force = in_force_.take_all();
  return b;
}

}  // namespace pogo::flight
