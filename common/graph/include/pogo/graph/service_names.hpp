#pragma once
// The services' names: the prefix of their log lines, and the key of their pogo/status samples, by
// which a replay finds when each run of a core's service began.

#include <string_view>

namespace pogo::graph {

inline constexpr std::string_view kEmulatorService = "pogo-emulator";
inline constexpr std::string_view kMocapBridgeService = "pogo-mocap-bridge";
inline constexpr std::string_view kEstimatorService = "pogo-estimator";
inline constexpr std::string_view kControllerService = "pogo-controller";
inline constexpr std::string_view kRadioBridgeService = "pogo-radio-bridge";
inline constexpr std::string_view kRecorderService = "pogo-recorder";

}  // namespace pogo::graph
