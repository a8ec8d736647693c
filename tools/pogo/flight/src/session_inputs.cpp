#include "pogo/flight/session_inputs.hpp"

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
  for (auto& f : states_.take_all()) {
    for (auto& s : f.states()) b.states.push_back(std::move(s));
  }
  b.telemetry = telemetry_.take_all();
  for (auto& f : commands_.take_all()) {
    for (auto& c : f.commands()) b.commands.push_back(std::move(c));
  }
  b.radio = radio_.take_all();
  b.status = status_.take_all();
  b.in_force = in_force_.take_all();
  return b;
}

}  // namespace pogo::flight
