#pragma once
// The order in which a wake's commands go out. The links are served one packet at a time (several vehicles may share a
// Crazyradio), so when a wake finds more than one frame waiting (a shared radio slower than the frame rate, a stall) the
// frames are not replayed one after another:
//   - each vehicle's fly and safe-level commands are superseded by a newer command from the same controller (a setpoint
//     sent late is only a delay before the next); a stop is superseded by a newer command as well (the controller has
//     decided again), an emergency stop never (the supervisor latches it, and it goes out before anything newer);
//   - vehicles with a stop or an emergency stop go first, then safe levels, then flights;
//   - among equals, the vehicle whose last packet went out longest ago goes first, so a radio that cannot carry every
//     vehicle's setpoint within a frame still reaches each in turn, well inside the firmware's 500 ms watchdog.
// Pure: the caller says when each vehicle's last command went out.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "pogo/graph/samples.hpp"
#include "pogo/radio_bridge/command_owner.hpp"

namespace pogo::radio_bridge {

struct PendingCommand {
  graph::ControlCommand command;
  WriterId writer{};
};

struct CommandSchedule {
  std::vector<PendingCommand> order;  ///< to send, first to last; one vehicle's commands keep their order
  std::uint64_t superseded = 0;       ///< commands left out for a newer one
};

/// `wake` in arrival order (oldest first); last_sent_ns(vehicle) is when that vehicle's last command went out, nullopt
/// when none has.
CommandSchedule schedule_commands(const std::vector<PendingCommand>& wake,
                                  const std::function<std::optional<graph::StampNs>(graph::VehicleId)>& last_sent_ns);

}  // namespace pogo::radio_bridge
