#include "pogo/flight/session_inputs.hpp"

#include "pogo/dds/frame_topics.hpp"

namespace pogo::flight {

ReaderInputs::ReaderInputs(dds::Participant& p)
    : truth_(p, dds::kTruthFrameTopic),
      states_(p, dds::kStateFrameTopic),
      telemetry_(p, std::string(dds::kTelemetryFrameTopic.name), dds::deep_history_profile(dds::kTelemetryFrameTopic.profile)),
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
  dds::unpack_frames<msg::EmulatorTruthPubSubType>(truth_.take_all(), b.truth);
  dds::unpack_frames<msg::VehicleStatePubSubType>(states_.take_all(), b.states);
  dds::unpack_frames<msg::RadioTelemetryPubSubType>(telemetry_.take_all(), b.telemetry);
  dds::unpack_frames<msg::ControlCommandPubSubType>(commands_.take_all(), b.commands);
  b.radio = radio_.take_all();
  b.status = status_.take_all();
  b.in_force = in_force_.take_all();
  return b;
}

}  // namespace pogo::flight
