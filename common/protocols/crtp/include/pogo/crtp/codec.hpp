#pragma once
// One entry point per direction: every host-to-vehicle command the emulated Crazyflie understands, and
// everything the vehicle sends back in ACK payloads.

#include <variant>

#include "pogo/crtp/commander.hpp"
#include "pogo/crtp/console.hpp"
#include "pogo/crtp/generic_setpoint.hpp"
#include "pogo/crtp/link.hpp"
#include "pogo/crtp/localization.hpp"
#include "pogo/crtp/log.hpp"
#include "pogo/crtp/mem.hpp"
#include "pogo/crtp/message.hpp"
#include "pogo/crtp/packet.hpp"
#include "pogo/crtp/param.hpp"
#include "pogo/crtp/platform.hpp"
#include "pogo/crtp/supervisor.hpp"
#include "pogo/crtp/toc.hpp"

namespace pogo::crtp {

using Uplink = std::variant<RpytSetpoint, StopSetpoint, VelocityWorldSetpoint, ZDistanceSetpoint, HoverSetpoint,
                            FullStateSetpoint, PositionSetpoint, NotifySetpointStop, ExternalPosition, ExternalPose,
                            PackedPose, PackedPosition, LocalizationEmergencyStop, LocalizationEmergencyStopWatchdog,
                            SupervisorArm, SupervisorRecover, EmergencyStop, EmergencyStopWatchdog,
                            SupervisorInfoRequest, LinkEcho, NullPacket, SafelinkRequest, LinkSourceRequest,
                            ProtocolVersionRequest, FirmwareVersionRequest, DeviceTypeRequest, LogTocInfoRequest,
                            LogTocItemRequest, LogCreateBlock, LogAppendBlock, LogDeleteBlock, LogStartBlock, LogStartBlockV2,
                            LogStopBlock, LogReset, ParamTocInfoRequest, ParamTocItemRequest, ParamReadRequest,
                            ParamWriteRequest, ParamSetByName, ParamGetExtendedType, ParamPersistentStore,
                            ParamPersistentGetState, ParamPersistentClear, ParamGetDefaultValue, ParamGetExtendedTypeV2,
                            ParamGetDefaultValueV2, MemCountRequest, MemDetailsRequest, MemReadRequest, MemWriteRequest,
                            PlatformContinuousWave, PlatformArmRequest, PlatformRecoverRequest, PlatformUserNotification>;

/// A well-formed packet on a port or channel this library does not model (the high-level commander, ...).
struct UnknownPacket {
  Packet packet;
  bool operator==(const UnknownPacket&) const = default;
};

using Downlink = std::variant<ConsoleText, LinkEcho, RadioLinkStatus, SafelinkRequest, SupervisorInfoReply,
                              SupervisorArmReply, SupervisorRecoverReply, LinkSourceReply, ProtocolVersionReply,
                              FirmwareVersionReply, DeviceTypeReply, LogTocInfo, LogTocItem, LogControlReply, LogData,
                              ParamTocInfo, ParamTocItem, ParamReadReply, ParamWriteReply, ParamSetByNameReply,
                              ParamValueUpdated, ParamMiscReply<kParamGetExtendedType>,
                              ParamMiscReply<kParamPersistentStore>, ParamMiscReply<kParamPersistentGetState>,
                              ParamMiscReply<kParamPersistentClear>, ParamMiscReply<kParamGetDefaultValue>,
                              ParamMiscReply<kParamGetExtendedTypeV2>, ParamMiscReply<kParamGetDefaultValueV2>,
                              MemCountReply, MemDetailsReply, MemReadReply, MemWriteReply, PlatformContinuousWave,
                              PlatformArmReply, PlatformRecoverReply, PlatformEmptyReply, UnknownPacket>;

/// Any packet that is not exactly one Uplink message fails (kUnknownType for a port, channel or type
/// byte no message uses), including traffic this library does not model: the emulator logs and drops it.
proto::Result<Uplink> decode_uplink(const Packet& packet);

/// Packets on ports and channels no Downlink message uses come back as UnknownPacket; a packet where a
/// message is expected but malformed fails.
proto::Result<Downlink> decode_downlink(const Packet& packet);

/// The packet as it is, once its header and size are checked.
proto::Result<Packet> encode(const UnknownPacket& message);

proto::Result<Packet> encode_uplink(const Uplink& message);
proto::Result<Packet> encode_downlink(const Downlink& message);

}  // namespace pogo::crtp
