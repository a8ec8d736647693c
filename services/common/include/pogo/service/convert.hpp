#pragma once
// Between the IDL topic types and the plain samples the cores use. One place, so that every service
// maps fields, units and enums the same way. A sample from the wire with non-finite numbers or an
// unknown enum is refused (nullopt), never handed to a core.

#include <optional>

#include "pogo/graph/samples.hpp"
#include "pogo/msg/ControlCommand.h"
#include "pogo/msg/Goal.h"
#include "pogo/msg/MocapPose.h"
#include "pogo/msg/VehicleState.h"

namespace pogo::service {

msg::MocapPose to_msg(const graph::Pose& p);
std::optional<graph::Pose> from_msg(const msg::MocapPose& m);

msg::VehicleState to_msg(const graph::State& s);
std::optional<graph::State> from_msg(const msg::VehicleState& m);

msg::ControlCommand to_msg(const graph::Command& c);
std::optional<graph::Command> from_msg(const msg::ControlCommand& m);

msg::Goal to_msg(const graph::Goal& g);
std::optional<graph::Goal> from_msg(const msg::Goal& m);

}  // namespace pogo::service
