#pragma once
// The log variables and params an emulated Crazyflie serves: those of its firmware description (firmware_description.hpp,
// deploy/firmware/), each log variable read from the vehicle's state where the emulator simulates it (pm.*, motor.*,
// stabilizer.*, sys.*, supervisor.info, stateEstimate.*, gyro.*, acc.*, memTst.errCntW; simulated_log_reader()) and 0
// elsewhere, each param at its description's value (the emulator's battery thresholds are stored values over it, as a
// lab's vehicle stores its own: crazyflie.hpp).

#include "pogo/emulator/firmware_description.hpp"
#include "pogo/emulator/onboard_log.hpp"
#include "pogo/emulator/onboard_params.hpp"

namespace pogo::emulator {

std::vector<LogVariableDef> firmware_log_variables(const FirmwareDescription& firmware);
std::vector<ParamDef> firmware_params(const FirmwareDescription& firmware);

}  // namespace pogo::emulator
