#pragma once
// The host side of a vehicle's log and param subsystems, as cflib connects: it resets the vehicle's log blocks,
// fetches the log and param TOCs (from the cache on disk when the vehicle's CRC matches one there, else item by item,
// then stores them), writes the params its configuration lists, creates two log blocks and starts them
//   motors: motor.m1..m4 (as uint16), stabilizer.roll/pitch/yaw/thrust (float)   every motors_period_ms (>= 100 Hz)
//   power:  pm.vbat (float), pm.state (int8), pm.batteryLevel, sys.canfly/isFlying/isTumbled (uint8)
//           every power_period_ms (>= 10 Hz)
// and turns their data into RadioTelemetry samples, one per motors block, each stamped with the vehicle's own time of
// the block on this clock (log_clock.hpp) and queued until taken. Between the writes and the blocks it reads
// every param's value (as cflib does at connect), so the table of params (param_values()) is the vehicle's; while
// streaming it reads and writes single params for the tools (request_param()), one at a time, each answered
// (take_param_answers()) with the value the vehicle reports, and keeps the table up to date, also with the values the
// vehicle reports changed on its own (the misc channel's value-updated). Pure: time is the now_ns argument, the
// caller owns the link and sends what every call returns. One request is outstanding at a time; a request with no
// answer within request_timeout_s is sent again, up to max_retries times, and then the client fails with the
// reason (failure()), as it does for a param the vehicle does not have or refuses. Streaming with no log data for
// kSilenceS (a vehicle power-cycled, its blocks gone) starts the sequence again; so does a failed connect after
// kRetryAfterS, so a vehicle switched on late is picked up.

#include <cstdint>
#include <deque>
#include <span>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pogo/crtp/codec.hpp"
#include "pogo/crtp/toc_cache.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/radio_bridge/log_clock.hpp"

namespace pogo::radio_bridge {

struct TelemetryParams {
  bool enabled = true;
  std::string toc_cache_dir;  ///< empty: no cache (TOCs downloaded at every connect)
  int motors_period_ms = 10;
  int power_period_ms = 100;
  double request_timeout_s = 0.2;
  int max_retries = 10;
  std::vector<std::pair<std::string, double>> params;  ///< group.name and value, written at connect in this order
  void validate() const;                               ///< std::invalid_argument naming telemetry.<key>
};

class TelemetryClient {
 public:
  enum class Phase { kIdle, kResetting, kLogToc, kParamToc, kWritingParams, kReadingParams, kCreatingBlocks, kStreaming, kFailed };

  /// A tool's read or write of one param.
  struct ParamOp {
    std::uint64_t request_id = 0;
    bool write = false;
    std::string name;   ///< group.name
    double value = 0.0; ///< for a write
  };
  struct ParamAnswer {
    std::uint64_t request_id = 0;
    bool accepted = false;
    std::string reason;  ///< accepted: "name = value"; refused: why
  };

  TelemetryClient(const TelemetryParams& params, graph::VehicleId vehicle);

  /// Starts (or restarts) the connection sequence.
  std::vector<crtp::Packet> start(graph::StampNs now_ns);
  /// A downlink packet from the vehicle; packets that are not log or param answers are ignored.
  std::vector<crtp::Packet> on_packet(const crtp::Packet& packet, graph::StampNs now_ns);
  /// Resends the outstanding request when its time is up.
  std::vector<crtp::Packet> tick(graph::StampNs now_ns);
  /// The oldest sample not yet taken (one per motors block, stamped with the vehicle's own time of it: log_clock.hpp).
  /// At most kMaxQueued wait; older ones are dropped (counted: dropped_samples()).
  std::optional<graph::RadioTelemetry> take_sample();
  static constexpr std::size_t kMaxQueued = 64;
  std::uint64_t dropped_samples() const { return dropped_; }

  /// Queues a read or write of one param; done in order while streaming. One that cannot be done (not streaming, no
  /// such param, read-only, a value the type cannot hold) is answered at once, refused.
  std::vector<crtp::Packet> request_param(ParamOp op, graph::StampNs now_ns);
  std::vector<ParamAnswer> take_param_answers();
  /// Every param's value by TOC id (NaN: not read yet, or the vehicle has none), as the vehicle reported it.
  const std::vector<double>& param_values() const { return values_; }
  /// True once after the table changed (a connect, a value read, written or reported).
  bool take_table_changed();

  Phase phase() const { return phase_; }
  /// A request to the vehicle is outstanding: its answer is awaited (the caller reads the link promptly).
  bool awaiting() const { return pending_.has_value(); }
  const std::string& failure() const { return failure_; }
  const crtp::Toc& log_toc() const { return log_toc_; }
  const crtp::Toc& param_toc() const { return param_toc_; }
  bool log_toc_from_cache() const { return log_cached_; }
  bool param_toc_from_cache() const { return param_cached_; }
  std::uint64_t blocks() const { return blocks_; }
  std::uint64_t resends() const { return resends_; }
  std::uint64_t reconnects() const { return reconnects_; }

  static constexpr double kSilenceS = 1.0;
  static constexpr double kRetryAfterS = 5.0;

  static constexpr std::uint8_t kMotorsBlock = 1;
  static constexpr std::uint8_t kPowerBlock = 2;

 private:
  struct Pending {
    crtp::Packet packet;
    graph::StampNs sent_ns = 0;
    int retries = 0;
  };
  std::vector<crtp::Packet> ask(crtp::Packet p, graph::StampNs now_ns);
  std::vector<crtp::Packet> fail(std::string why);
  std::vector<crtp::Packet> next_toc_item(crtp::TocKind kind, graph::StampNs now_ns);
  std::vector<crtp::Packet> toc_done(crtp::TocKind kind, graph::StampNs now_ns);
  std::vector<crtp::Packet> next_param(graph::StampNs now_ns);
  std::vector<crtp::Packet> next_block_command(graph::StampNs now_ns);
  std::vector<crtp::Packet> next_read(graph::StampNs now_ns);
  std::vector<crtp::Packet> next_op(graph::StampNs now_ns);
  std::vector<crtp::Packet> on_param_answer(const crtp::Downlink& down, graph::StampNs now_ns);
  void answer_op(bool accepted, std::string reason);
  /// Stores a value the vehicle reported for param `id` (raw bytes in the TOC's type); the value, if it decodes.
  std::optional<double> store_value(std::uint16_t id, std::span<const std::uint8_t> bytes);
  std::string describe(std::uint16_t id) const;
  std::vector<crtp::Packet> on_toc_info(crtp::TocKind kind, std::uint16_t count, std::uint32_t crc, graph::StampNs now_ns);
  /// A downlink packet while a TOC of `kind` is fetched: its info, or one of its items.
  template <class Info, class Item>
  std::vector<crtp::Packet> on_toc_answer(crtp::TocKind kind, const crtp::Downlink& down, graph::StampNs now_ns);
  std::vector<crtp::Packet> on_toc_item(crtp::TocKind kind, const std::optional<crtp::TocItem>& item, graph::StampNs now_ns);
  void on_data(const crtp::LogData& d, graph::StampNs now_ns);

  TelemetryParams p_;
  graph::VehicleId vehicle_;
  Phase phase_ = Phase::kIdle;
  std::string failure_;
  std::optional<Pending> pending_;
  crtp::Toc log_toc_, param_toc_;
  std::uint16_t toc_count_ = 0;
  bool log_cached_ = false, param_cached_ = false;
  std::size_t next_param_ = 0;
  std::vector<crtp::Packet> block_commands_;
  std::size_t next_block_command_ = 0;
  std::vector<crtp::VarType> motors_types_, power_types_;
  graph::RadioTelemetry sample_{};
  bool have_power_ = false;
  std::deque<graph::RadioTelemetry> ready_;
  std::uint64_t dropped_ = 0;
  LogClock log_clock_;
  std::uint64_t blocks_ = 0;
  std::uint64_t resends_ = 0;
  std::uint64_t reconnects_ = 0;
  graph::StampNs last_data_ns_ = 0;
  graph::StampNs failed_ns_ = 0;
  std::vector<double> values_;
  std::size_t next_read_ = 0;
  bool table_changed_ = false;
  std::deque<ParamOp> ops_;
  std::optional<ParamOp> op_;  ///< the one outstanding
  std::vector<ParamAnswer> answers_;
};

}  // namespace pogo::radio_bridge
