# The smallest firmware the stack flies with: only the log variables and params the emulator simulates or acts on,
# with the types, flags and defaults of a stock Crazyflie 2.1 (see crazyflie21.yaml, whose sources these are). A connect
# from scratch reads 25 TOC items instead of about 530: for benchmarks of large emulated fleets, not for meeting a
# client with what a real vehicle serves. Format: services/emulator/core/include/pogo/emulator/firmware_description.hpp.
log:  # [group.name, type] in TOC order: the item ids are the positions
  - [supervisor.info, uint16_t]
  - [sys.canfly, uint8_t]
  - [sys.isFlying, uint8_t]
  - [sys.isTumbled, uint8_t]
  - [motor.m1, uint16_t]
  - [motor.m2, uint16_t]
  - [motor.m3, uint16_t]
  - [motor.m4, uint16_t]
  - [stabilizer.roll, float]
  - [stabilizer.pitch, float]
  - [stabilizer.yaw, float]
  - [stabilizer.thrust, float]
  - [acc.z, float]              # the touchdown the safe level feels (crazyflie/felt_touchdown.hpp)
  - [pm.vbat, float]
  - [pm.vbatMV, uint16_t]
  - [pm.state, int8_t]
  - [pm.batteryLevel, uint8_t]
params:  # [group.name, type, flags (r read-only, c core, p persistent), the value a booted vehicle reads]
  - [supervisor.landedTimeout, uint16_t, "p", 3000]
  - [stabilizer.stop, uint8_t, "c", 0]
  - [powerDist.idleThrust, uint32_t, "cp", 0]
  - [firmware.revision0, uint32_t, "r", 0]
  - [firmware.revision1, uint16_t, "r", 0]
  - [firmware.modified, uint8_t, "r", 1]
  - [pm.lowVoltage, float, "cp", 3.2]
  - [pm.criticalLowVoltage, float, "cp", 3.0]
