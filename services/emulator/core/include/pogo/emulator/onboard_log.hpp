#pragma once
// The emulated firmware's log subsystem (log.c): a TOC of named variables, up to 16 blocks over at most 128
// variables, each block's values at most 26 bytes, sent every period with the firmware's 24-bit millisecond
// timestamp. Requests are answered as the firmware answers them (errno in the control reply); what is due is
// produced by due(). The variables are read from the vehicle's OnboardState at the moment a block is sent, through
// plain functions (no captures), so a copied or reassigned server reads the state it is handed, never a stale one.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pogo/crtp/codec.hpp"
#include "pogo/crtp/toc_cache.hpp"
#include "pogo/graph/stamps.hpp"

namespace pogo::emulator {

using graph::StampNs;

/// What the firmware's log variables read, built by the vehicle when a block falls due. The state estimate is the
/// plant's truth: the emulated firmware flies on it (attitude_controller.hpp).
struct OnboardState {
  double vbat_v = 0.0;
  int pm_state = 0;       ///< PmState
  int battery_level = 0;  ///< 0..90
  std::array<double, 4> motor_pwm{};
  double roll_deg = 0.0;
  double pitch_deg = 0.0;  ///< the firmware's legacy sign: minus the right-handed pitch (nose up is negative)
  double yaw_deg = 0.0;
  double thrust = 0.0;     ///< the commanded thrust, in PWM units as control.thrust
  bool can_fly = true;
  bool is_flying = false;
  bool is_tumbled = false;
  std::uint16_t supervisor_info = 0;          ///< the supervisor's state bitfield (supervisor.hpp)
  std::array<double, 3> position_m{};         ///< world, z up
  std::array<double, 3> velocity_mps{};       ///< world
  std::array<double, 4> quaternion_xyzw{0.0, 0.0, 0.0, 1.0};  ///< body to world
  std::array<double, 3> rate_dps{};           ///< body, as gyro.x/y/z
  std::array<double, 3> acc_g{0.0, 0.0, 1.0}; ///< the specific force in the body frame, in g, as acc.x/y/z (filtered: accelerometer.hpp)
  double tester_write_errors = 0.0;           ///< memTst.errCntW
};

using LogReader = double (*)(const OnboardState&);

struct LogVariableDef {
  std::string group;
  std::string name;
  crtp::VarType type;  ///< its storage type, as the TOC reports it
  LogReader read = nullptr;
};

/// What a log variable of the firmware reads here: a reader of OnboardState for those the emulator simulates, nullptr
/// for the rest (they read 0, as a variable the firmware's code never sets).
LogReader simulated_log_reader(const std::string& full_name);

class OnboardLog {
 public:
  /// Throws std::invalid_argument for a name too long for a TOC item, a variable without a reader, or what
  /// crtp::check_toc() refuses (a type the log does not define, an empty name, a name twice).
  explicit OnboardLog(std::vector<LogVariableDef> variables);

  /// The answer to a log request received at now_ns (TOC or control): the firmware answers every one. Only the
  /// starts use the time (the first values go out at once).
  crtp::Downlink handle(const crtp::LogTocInfoRequest&, StampNs now_ns) const;
  crtp::Downlink handle(const crtp::LogTocItemRequest& m, StampNs now_ns) const;
  crtp::Downlink handle(const crtp::LogCreateBlock& m, StampNs now_ns);
  crtp::Downlink handle(const crtp::LogAppendBlock& m, StampNs now_ns);
  crtp::Downlink handle(const crtp::LogDeleteBlock& m, StampNs now_ns);
  crtp::Downlink handle(const crtp::LogStartBlock& m, StampNs now_ns);
  crtp::Downlink handle(const crtp::LogStartBlockV2& m, StampNs now_ns);
  crtp::Downlink handle(const crtp::LogStopBlock& m, StampNs now_ns);
  crtp::Downlink handle(const crtp::LogReset& m, StampNs now_ns);

  /// Whether a started block's time has come: the vehicle builds its OnboardState for due() only then.
  bool any_due(StampNs now_ns) const;
  /// The data packets of every started block whose time has come (a block of period 0 once), timestamped in
  /// milliseconds since `boot_ns`.
  std::vector<crtp::LogData> due(StampNs now_ns, StampNs boot_ns, const OnboardState& state);

  const crtp::Toc& toc() const { return toc_; }
  std::size_t blocks() const { return blocks_.size(); }
  std::uint64_t unsendable() const { return unsendable_; }  ///< blocks not sent for a non-finite float

 private:
  struct Block {
    std::vector<crtp::LogVariable> variables;
    std::size_t bytes = 0;
    std::optional<StampNs> period_ns;  ///< started; 0 = once
    StampNs next_ns = 0;
  };
  std::uint8_t append(Block& b, const std::vector<crtp::LogVariable>& vars);
  crtp::Downlink start(std::uint8_t command, std::uint8_t block, StampNs period_ns, StampNs now_ns);
  std::size_t operations() const;

  std::vector<LogVariableDef> defs_;
  crtp::Toc toc_;
  std::map<std::uint8_t, Block> blocks_;
  std::uint64_t unsendable_ = 0;
};

/// The TOC's CRC as the emulated firmware reports it: CRC-32 over each item's type byte and group.name. The firmware
/// chains its CRC differently (per item, over the previous CRC); a client only compares it, as the cache key.
std::uint32_t toc_crc(const std::vector<crtp::TocItem>& items);

/// A TOC of these items, checked (crtp::check_toc(), and each name within the 26 bytes of an item), with its CRC;
/// throws std::invalid_argument naming the item.
crtp::Toc checked_toc(crtp::TocKind kind, std::vector<crtp::TocItem> items);

}  // namespace pogo::emulator
