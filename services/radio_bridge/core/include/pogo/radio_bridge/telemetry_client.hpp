#pragma once
// The host side of a vehicle's platform, log and param subsystems, connecting as cflib does but reading only what the
// graph uses:
//   platform         the link source and the CRTP protocol version (protocol_version(): which port the vehicle takes
//                    arming and the emergency stop on; TOC v2 needs 4 or later)
//   resetting        the vehicle's log blocks
//   log TOC          from the cache on disk when the vehicle's CRC matches one there, else item by item, then stored;
//                    then the log variables the telemetry wants are looked up (below)
//   param TOC        the same
//   writing params   telemetry.params, each checked against the vehicle's echo
//   reading params   telemetry.read_params (a table of every param's value is cflib's connect, 205 reads a vehicle:
//                    here the rest are read when a tool asks, request_param())
//   creating blocks  two log blocks, started:
//     motors: motor.m1..m4 (as uint16), stabilizer.roll/pitch/yaw/thrust (float), acc.z (as FP16)
//                                                                                            every motors_period_ms
//     power:  pm.vbat (float), pm.state (int8), pm.batteryLevel, sys.canfly/isFlying/isTumbled (uint8),
//             supervisor.info (uint16)                                                       every power_period_ms
// A variable the vehicle's firmware does not have is left out, with the rest of its group (the four motors, the three
// attitude angles, the three sys flags), and named in missing(); its sample fields read 0 and their has_ flag false (a
// firmware without the power manager streams motors and attitude, and no battery reading). A variable or param named
// in telemetry.require, or a param to write, that the vehicle lacks fails the connect instead. One sample per motors
// block (per power block when there is no motors block), stamped with the vehicle's own time of the block on this clock
// (log_clock.hpp) and queued until taken.
//
// Pure: time is the now_ns argument, the caller owns the link and sends what every call returns. One request is
// outstanding at a time; a request with no answer within eight smoothed round trips (at least 20 ms, doubled at each
// try, at most request_timeout_s) is sent again, up to max_retries times (a firmware's 5-datagram receive queue drops
// requests when full, a radio loses packets), and then the connect fails with the reason
// (failure()), as it does for what the vehicle lacks or refuses. A connect that failed on what the vehicle lacks or
// refuses is tried again after a back-off of 1 s doubling to 30 s, one that got no answer every second
// (connect_failures() counts both); streaming with no log data for kSilenceS (a vehicle power-cycled, its blocks gone)
// starts the sequence again at once.

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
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
  std::vector<std::string> read_params;                ///< group.name, read at connect
  std::vector<std::string> require;                    ///< log variables or params the connect fails without
  void validate() const;                               ///< std::invalid_argument naming telemetry.<key>
};

class TelemetryClient {
 public:
  using Phase = graph::ConnectPhase;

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
  /// A downlink packet from the vehicle; packets that are not platform, log or param answers are ignored.
  std::vector<crtp::Packet> on_packet(const crtp::Packet& packet, graph::StampNs now_ns);
  /// Resends the outstanding request when its time is up; starts a connect again when its back-off or a silence is over.
  std::vector<crtp::Packet> tick(graph::StampNs now_ns);
  /// The oldest sample not yet taken. At most kMaxQueued wait; older ones are dropped (counted: dropped_samples()).
  std::optional<graph::RadioTelemetry> take_sample();
  static constexpr std::size_t kMaxQueued = 64;
  std::uint64_t dropped_samples() const { return dropped_; }

  /// Queues a read or write of one param; done in order while streaming. One that cannot be done (not streaming, no
  /// such param, read-only, a value the type cannot hold) is answered at once, refused.
  std::vector<crtp::Packet> request_param(ParamOp op, graph::StampNs now_ns);
  std::vector<ParamAnswer> take_param_answers();
  /// Every param's value by TOC id (NaN: not read yet), as the vehicle reported it.
  const std::vector<double>& param_values() const { return values_; }
  /// True once after the table changed (a connect, a value read, written or reported).
  bool take_table_changed();

  Phase phase() const { return phase_; }
  /// A request to the vehicle is outstanding: its answer is awaited (the caller reads the link promptly).
  bool awaiting() const { return pending_.has_value(); }
  const std::string& failure() const { return failure_; }
  /// The log variables (and telemetry.read_params) the vehicle lacks, as of its last log and param TOCs.
  const std::vector<std::string>& missing() const { return missing_; }
  /// connect_problem of pogo/radio/status: the failure while failed, else what is missing; empty when all is there.
  std::string problem() const;
  /// The connect's progress for pogo/radio/status: phase, attempts, failures, TOC items, params read, its time.
  void describe_connect(graph::RadioLinkStatus& status) const;
  std::optional<std::int32_t> protocol_version() const { return protocol_version_; }
  const crtp::Toc& log_toc() const { return log_toc_; }
  const crtp::Toc& param_toc() const { return param_toc_; }
  bool log_toc_from_cache() const { return log_cached_; }
  bool param_toc_from_cache() const { return param_cached_; }
  std::uint64_t blocks() const { return blocks_; }
  std::uint64_t resends() const { return resends_; }
  /// Requests the current (or last) connect has sent, its resends included.
  std::uint64_t connect_requests() const { return connect_requests_; }
  std::uint64_t reconnects() const { return reconnects_; }  ///< connects started again after a silence
  std::uint64_t connect_attempts() const { return attempts_; }
  std::uint64_t connect_failures() const { return failures_; }
  /// From the start of the connect that streamed last to its streaming; nothing before one did.
  std::optional<double> connect_s() const { return connect_s_; }
  /// When a failed connect is tried again.
  graph::StampNs retry_at_ns() const { return retry_at_ns_; }

  /// 50 motors blocks missed (5 power blocks for a vehicle without motors variables): the vehicle restarted (its
  /// blocks gone) or is out of reach. With the connect from the cache after it, below the controller's
  /// battery.max_age_s, so a take-off right after a power cycle finds a reading.
  static constexpr double kSilenceS = 0.5;
  static constexpr double kShortestTimeoutS = 0.02;
  static constexpr double kFirstRetryS = 1.0;
  static constexpr double kLongestRetryS = 30.0;

  static constexpr std::uint8_t kMotorsBlock = 1;
  static constexpr std::uint8_t kPowerBlock = 2;

 private:
  struct Pending {
    crtp::Packet packet;
    graph::StampNs sent_ns = 0;
    int retries = 0;
  };
  /// One log variable a block carries: where its value goes in the sample.
  struct BlockField {
    crtp::VarType fetch_as;
    int field;
  };
  std::vector<crtp::Packet> ask(crtp::Packet p, graph::StampNs now_ns);
  /// The outstanding request's answer came at now_ns: its round trip times the link.
  void answered(graph::StampNs now_ns);
  graph::StampNs timeout_ns(int retries) const;
  enum class Failure { kPermanent, kNoAnswer };
  std::vector<crtp::Packet> fail(std::string why, graph::StampNs now_ns, Failure kind = Failure::kPermanent);
  std::vector<crtp::Packet> on_platform(const crtp::Downlink& down, graph::StampNs now_ns);
  std::vector<crtp::Packet> next_toc_item(crtp::TocKind kind, graph::StampNs now_ns);
  std::vector<crtp::Packet> toc_done(crtp::TocKind kind, graph::StampNs now_ns);
  /// Picks the blocks' variables from the log TOC; the reason to fail, or empty.
  std::string plan_blocks();
  std::string check_required() const;
  std::vector<crtp::Packet> next_param(graph::StampNs now_ns);
  std::vector<crtp::Packet> next_block_command(graph::StampNs now_ns);
  std::vector<crtp::Packet> next_read(graph::StampNs now_ns);
  std::vector<crtp::Packet> next_op(graph::StampNs now_ns);
  std::vector<crtp::Packet> on_param_answer(const crtp::Downlink& down, graph::StampNs now_ns);
  void answer_op(bool accepted, std::string reason);
  /// Stores a value the vehicle reported for param `id` (raw bytes in the TOC's type); the value, if it decodes.
  std::optional<double> store_value(std::uint16_t id, std::span<const std::uint8_t> bytes);
  std::string describe(std::uint16_t id) const;
  std::string progress() const;
  std::vector<crtp::Packet> on_toc_info(crtp::TocKind kind, std::uint16_t count, std::uint32_t crc, graph::StampNs now_ns);
  /// A downlink packet while a TOC of `kind` is fetched: its info, or one of its items.
  template <class Info, class Item>
  std::vector<crtp::Packet> on_toc_answer(crtp::TocKind kind, const crtp::Downlink& down, graph::StampNs now_ns);
  std::vector<crtp::Packet> on_toc_item(crtp::TocKind kind, const std::optional<crtp::TocItem>& item, graph::StampNs now_ns);
  void on_data(const crtp::LogData& d, graph::StampNs now_ns);
  void emit(graph::StampNs stamp_ns, std::uint32_t timestamp_ms);

  TelemetryParams p_;
  graph::VehicleId vehicle_;
  Phase phase_ = Phase::kOff;
  std::string failure_;
  std::optional<Pending> pending_;
  std::optional<std::int32_t> protocol_version_;
  crtp::Toc log_toc_, param_toc_;
  std::uint16_t toc_count_ = 0;
  bool log_cached_ = false, param_cached_ = false;
  std::vector<std::string> missing_;
  std::size_t next_param_ = 0;
  std::vector<crtp::Packet> block_commands_;
  std::size_t next_block_command_ = 0;
  std::vector<BlockField> motors_fields_, power_fields_;
  graph::RadioTelemetry sample_{};
  bool have_power_ = false;
  std::deque<graph::RadioTelemetry> ready_;
  std::uint64_t dropped_ = 0;
  LogClock log_clock_;
  std::uint64_t blocks_ = 0;
  std::uint64_t resends_ = 0;
  std::uint64_t connect_requests_ = 0;
  std::optional<double> srtt_s_;  ///< smoothed round trip of requests answered at their first try
  std::uint64_t reconnects_ = 0;
  std::uint64_t attempts_ = 0;
  std::uint64_t failures_ = 0;
  std::uint64_t failures_in_a_row_ = 0;
  graph::StampNs started_ns_ = 0;
  graph::StampNs retry_at_ns_ = 0;
  std::optional<double> connect_s_;
  graph::StampNs last_data_ns_ = 0;
  std::vector<double> values_;
  std::vector<std::uint16_t> to_read_;
  std::size_t next_read_ = 0;
  bool table_changed_ = false;
  std::deque<ParamOp> ops_;
  std::optional<ParamOp> op_;  ///< the one outstanding
  std::vector<ParamAnswer> answers_;
};

}  // namespace pogo::radio_bridge
