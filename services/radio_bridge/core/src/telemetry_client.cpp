#include "pogo/radio_bridge/telemetry_client.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>

#include "pogo/crtp/param.hpp"

namespace pogo::radio_bridge {
namespace {

template <class M>
crtp::Packet packet_of(const M& m) {
  // Every request here is built from checked values (ids from the TOC, encoded values): encoding cannot fail.
  return crtp::encode(m).value();
}

constexpr double kDegToRad = M_PI / 180.0;
constexpr std::size_t kProblemChars = 256;  // RadioLinkStatus.connect_problem's bound

// Where a log variable's value goes in the sample.
enum Field : int { kM1, kM2, kM3, kM4, kRoll, kPitch, kYaw, kThrust, kAccZ, kVbat, kPmState, kBatteryLevel, kCanFly, kIsFlying, kIsTumbled, kSupervisorInfo };

struct Wanted {
  const char* name;
  crtp::VarType fetch_as;  // motor.m1..m4 are uint16 PWM (uint32 in older firmware): two bytes carry them
  Field field;
};

// The telemetry's variables in groups a sample field depends on whole; each group in one block, in packet order
// (8 + 16 + 2 and 4 + 1 + 1 + 3 + 2 bytes, within the 26 of a block).
struct Group {
  std::vector<Wanted> members;
  std::uint8_t block;
  bool graph::RadioTelemetry::*present;
};
const std::vector<Group>& groups() {
  using V = crtp::VarType;
  static const std::vector<Group> g{
      {{{"motor.m1", V::kUint16, kM1}, {"motor.m2", V::kUint16, kM2}, {"motor.m3", V::kUint16, kM3}, {"motor.m4", V::kUint16, kM4}},
       TelemetryClient::kMotorsBlock, &graph::RadioTelemetry::has_motors},
      {{{"stabilizer.roll", V::kFloat, kRoll}, {"stabilizer.pitch", V::kFloat, kPitch}, {"stabilizer.yaw", V::kFloat, kYaw}},
       TelemetryClient::kMotorsBlock, &graph::RadioTelemetry::has_attitude},
      {{{"stabilizer.thrust", V::kFloat, kThrust}}, TelemetryClient::kMotorsBlock, &graph::RadioTelemetry::has_thrust},
      // A half float fills the block's 26 bytes: 0.004 g steps at 4 g, for the touchdown the safe level feels.
      {{{"acc.z", V::kFp16, kAccZ}}, TelemetryClient::kMotorsBlock, &graph::RadioTelemetry::has_acc_z},
      {{{"pm.vbat", V::kFloat, kVbat}}, TelemetryClient::kPowerBlock, &graph::RadioTelemetry::has_vbat},
      {{{"pm.state", V::kInt8, kPmState}}, TelemetryClient::kPowerBlock, &graph::RadioTelemetry::has_power_state},
      {{{"pm.batteryLevel", V::kUint8, kBatteryLevel}}, TelemetryClient::kPowerBlock, &graph::RadioTelemetry::has_battery_level},
      {{{"sys.canfly", V::kUint8, kCanFly}, {"sys.isFlying", V::kUint8, kIsFlying}, {"sys.isTumbled", V::kUint8, kIsTumbled}},
       TelemetryClient::kPowerBlock, &graph::RadioTelemetry::has_sys_flags},
      {{{"supervisor.info", V::kUint16, kSupervisorInfo}}, TelemetryClient::kPowerBlock, &graph::RadioTelemetry::has_supervisor_info},
  };
  return g;
}

void set_field(graph::RadioTelemetry& s, int field, double v) {
  switch (field) {
    case kM1:
    case kM2:
    case kM3:
    case kM4: s.motor_pwm[static_cast<std::size_t>(field - kM1)] = static_cast<std::uint16_t>(v); break;
    case kRoll: s.roll_rad = v * kDegToRad; break;
    case kPitch: s.pitch_rad = -v * kDegToRad; break;  // the firmware logs the legacy, inverted pitch
    case kYaw: s.yaw_rad = v * kDegToRad; break;
    case kThrust: s.thrust_pwm = v; break;
    case kAccZ: s.acc_z_g = v; break;
    case kVbat: s.vbat_v = v; break;
    case kPmState:
      s.power_state = graph::enum_from_int<graph::PowerState>(static_cast<long long>(v)).value_or(graph::PowerState::kBattery);
      break;
    case kBatteryLevel: s.battery_level_pct = static_cast<std::uint16_t>(v); break;
    case kCanFly: s.can_fly = v != 0.0; break;
    case kIsFlying: s.is_flying = v != 0.0; break;
    case kIsTumbled: s.is_tumbled = v != 0.0; break;
    case kSupervisorInfo: s.supervisor_info = static_cast<std::uint16_t>(v); break;
    default: break;
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void TelemetryParams::validate() const {
  if (motors_period_ms < 1 || motors_period_ms > 10) throw std::invalid_argument("telemetry.motors_period_ms must be 1..10 ms (>= 100 Hz)");
  if (power_period_ms < 10 || power_period_ms > 100) throw std::invalid_argument("telemetry.power_period_ms must be 10..100 ms (>= 10 Hz)");
  if (!(request_timeout_s >= TelemetryClient::kShortestTimeoutS && request_timeout_s <= 10.0)) {
    throw std::invalid_argument("telemetry.request_timeout_s must be in [0.02, 10] s");
  }
  if (max_retries < 0 || max_retries > 1000) throw std::invalid_argument("telemetry.max_retries must be 0..1000");
  const auto dotted = [](const std::string& key, const std::string& name) {
    const auto dot = name.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) {
      throw std::invalid_argument("telemetry." + key + ": '" + name + "' is not group.name");
    }
  };
  for (const auto& [name, value] : params) {
    dotted("params", name);
    if (!std::isfinite(value)) throw std::invalid_argument("telemetry.params." + name + " must be finite");
  }
  for (const auto& name : read_params) dotted("read_params", name);
  for (const auto& name : require) dotted("require", name);
}

TelemetryClient::TelemetryClient(const TelemetryParams& params, graph::VehicleId vehicle) : p_(params), vehicle_(vehicle) {
  p_.validate();
  log_toc_.kind = crtp::TocKind::kLog;
  param_toc_.kind = crtp::TocKind::kParam;
}

std::vector<crtp::Packet> TelemetryClient::ask(crtp::Packet p, graph::StampNs now_ns) {
  pending_ = Pending{p, now_ns, 0};
  if (phase_ != Phase::kStreaming) ++connect_requests_;
  return {std::move(p)};
}

void TelemetryClient::answered(graph::StampNs now_ns) {
  // Karn's rule: only a request answered at its first try times the link (an answer to a resend may be the first's).
  if (pending_ && pending_->retries == 0) {
    const double rtt_s = static_cast<double>(now_ns - pending_->sent_ns) * 1e-9;
    srtt_s_ = srtt_s_ ? 0.875 * *srtt_s_ + 0.125 * rtt_s : rtt_s;
  }
  pending_.reset();
}

graph::StampNs TelemetryClient::timeout_ns(int retries) const {
  // Eight round trips, at least 20 ms, doubled at every try of one request, at most request_timeout_s: a lost request
  // on a fast link is sent again in milliseconds, not at a radio's pace, and a link slower than the estimate (whose
  // answers all come after a resend, so it cannot learn from them) still gets its answer within a few tries.
  const double base = srtt_s_ ? std::max(8.0 * *srtt_s_, kShortestTimeoutS) : p_.request_timeout_s;
  const double t = std::min(base * std::pow(2.0, std::min(retries, 16)), p_.request_timeout_s);
  return static_cast<graph::StampNs>(t * 1e9);
}

std::vector<crtp::Packet> TelemetryClient::fail(std::string why, graph::StampNs now_ns, Failure kind) {
  if (op_) answer_op(false, "the link to the vehicle failed: " + why);
  phase_ = Phase::kFailed;
  failure_ = std::move(why);
  pending_.reset();
  ++failures_;
  // A vehicle that lacks what is required or refuses it will do so again: 1 s, 2 s, 4 s, ... 30 s, not at the radio's
  // pace. One that did not answer may be back in a moment (a radio shadow, a reboot): every second, so that its
  // telemetry, and the battery rules on it, return with it.
  double wait_s = kFirstRetryS;
  if (kind == Failure::kPermanent) {
    ++failures_in_a_row_;
    wait_s = std::min(kLongestRetryS, kFirstRetryS * std::pow(2.0, static_cast<double>(std::min<std::uint64_t>(failures_in_a_row_ - 1, 16))));
  }
  retry_at_ns_ = now_ns + static_cast<graph::StampNs>(wait_s * 1e9);
  return {};
}

std::vector<crtp::Packet> TelemetryClient::start(graph::StampNs now_ns) {
  if (op_) answer_op(false, "the link to the vehicle was connected again before the answer came");
  while (!ops_.empty()) {
    op_ = ops_.front();
    ops_.pop_front();
    answer_op(false, "the link to the vehicle was connected again before the request went out");
  }
  phase_ = Phase::kPlatform;
  ++attempts_;
  connect_requests_ = 0;
  started_ns_ = now_ns;
  failure_.clear();
  protocol_version_.reset();
  srtt_s_.reset();  // the link may have changed (another radio, a vehicle further away)
  log_toc_ = crtp::Toc{crtp::TocKind::kLog, 0, {}};
  param_toc_ = crtp::Toc{crtp::TocKind::kParam, 0, {}};
  toc_count_ = 0;
  missing_.clear();
  to_read_.clear();
  next_read_ = 0;
  values_.clear();
  table_changed_ = true;
  have_power_ = false;
  ready_.clear();
  log_clock_.reset();
  return ask(packet_of(crtp::LinkSourceRequest{}), now_ns);
}

std::vector<crtp::Packet> TelemetryClient::tick(graph::StampNs now_ns) {
  if (phase_ == Phase::kStreaming && now_ns - last_data_ns_ > static_cast<graph::StampNs>(kSilenceS * 1e9)) {
    ++reconnects_;
    return start(now_ns);
  }
  if (phase_ == Phase::kFailed && now_ns >= retry_at_ns_) return start(now_ns);
  if (!pending_) return {};
  if (now_ns - pending_->sent_ns < timeout_ns(pending_->retries)) return {};
  if (pending_->retries >= p_.max_retries && phase_ == Phase::kStreaming && op_) {
    pending_.reset();
    answer_op(false, "no answer from the vehicle after " + std::to_string(p_.max_retries + 1) + " tries");
    return next_op(now_ns);
  }
  if (pending_->retries >= p_.max_retries) {
    const crtp::Packet& p = pending_->packet;
    const char* what = p.port == 5 ? "log" : p.port == 2 ? "param" : "platform";
    return fail(std::string("no answer from the vehicle to a ") + what + " request (port " + std::to_string(p.port) + ", " +
                    progress() + ") after " + std::to_string(p_.max_retries + 1) + " tries",
                now_ns, Failure::kNoAnswer);
  }
  ++pending_->retries;
  ++resends_;
  if (phase_ != Phase::kStreaming) ++connect_requests_;
  pending_->sent_ns = now_ns;
  return {pending_->packet};
}

std::string TelemetryClient::progress() const {
  switch (phase_) {
    case Phase::kPlatform: return "asking its protocol version";
    case Phase::kResetting: return "resetting its log blocks";
    case Phase::kLogToc: return "log TOC item " + std::to_string(log_toc_.items.size()) + " of " + std::to_string(toc_count_);
    case Phase::kParamToc: return "param TOC item " + std::to_string(param_toc_.items.size()) + " of " + std::to_string(toc_count_);
    case Phase::kWritingParams: return "writing telemetry.params";
    case Phase::kReadingParams: return "reading param " + std::to_string(next_read_ + 1) + " of " + std::to_string(to_read_.size());
    case Phase::kCreatingBlocks: return "creating its log blocks";
    default: return std::string(graph::enum_label(phase_));
  }
}

std::vector<crtp::Packet> TelemetryClient::on_platform(const crtp::Downlink& down, graph::StampNs now_ns) {
  if (!pending_) return {};
  if (const auto* source = std::get_if<crtp::LinkSourceReply>(&down); source != nullptr && pending_->packet.port == 15) {
    answered(now_ns);
    if (source->text.rfind("Bitcraze Crazyflie", 0) != 0) {
      return fail("the vehicle's link source is '" + source->text + "', not \"Bitcraze Crazyflie\": a firmware before CRTP protocol 1", now_ns);
    }
    return ask(packet_of(crtp::ProtocolVersionRequest{}), now_ns);
  }
  if (const auto* v = std::get_if<crtp::ProtocolVersionReply>(&down); v != nullptr && pending_->packet.port == 13) {
    answered(now_ns);
    protocol_version_ = v->version;
    if (v->version < crtp::kTocV2ProtocolVersion) {
      return fail("the vehicle speaks CRTP protocol " + std::to_string(v->version) + ", below the 4 of the log and param TOC v2 "
                  "this bridge reads: update its firmware", now_ns);
    }
    phase_ = Phase::kResetting;
    return ask(packet_of(crtp::LogReset{}), now_ns);
  }
  return {};
}

std::vector<crtp::Packet> TelemetryClient::on_toc_info(crtp::TocKind kind, std::uint16_t count, std::uint32_t crc,
                                                        graph::StampNs now_ns) {
  crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  toc.crc = crc;
  toc.items.clear();
  toc_count_ = count;
  if (!p_.toc_cache_dir.empty()) {
    const auto cached = crtp::TocCache(p_.toc_cache_dir).load(kind, crc);
    // A damaged file is downloaded again (and replaced); no file is a plain miss.
    if (cached && cached->has_value() && (*cached)->items.size() == count) {
      toc = **cached;
      (kind == crtp::TocKind::kLog ? log_cached_ : param_cached_) = true;
      return toc_done(kind, now_ns);
    }
  }
  (kind == crtp::TocKind::kLog ? log_cached_ : param_cached_) = false;
  return next_toc_item(kind, now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_toc_item(crtp::TocKind kind, graph::StampNs now_ns) {
  const crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  if (toc.items.size() >= toc_count_) return toc_done(kind, now_ns);
  const auto id = static_cast<std::uint16_t>(toc.items.size());
  return kind == crtp::TocKind::kLog ? ask(packet_of(crtp::LogTocItemRequest{id}), now_ns)
                                     : ask(packet_of(crtp::ParamTocItemRequest{id}), now_ns);
}

std::vector<crtp::Packet> TelemetryClient::on_toc_item(crtp::TocKind kind, const std::optional<crtp::TocItem>& item,
                                                        graph::StampNs now_ns) {
  crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  if (!item) {
    return fail(std::string(kind == crtp::TocKind::kLog ? "log" : "param") + " TOC item " + std::to_string(toc.items.size()) +
                    " missing though the vehicle counts " + std::to_string(toc_count_),
                now_ns);
  }
  if (item->id != toc.items.size()) return {};  // an answer to an earlier try: wait for the one asked for
  answered(now_ns);
  toc.items.push_back(*item);
  return next_toc_item(kind, now_ns);
}

template <class Info, class Item>
std::vector<crtp::Packet> TelemetryClient::on_toc_answer(crtp::TocKind kind, const crtp::Downlink& down, graph::StampNs now_ns) {
  const crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  // The info answers the one-byte info request; an item while the download runs.
  if (const auto* info = std::get_if<Info>(&down); info != nullptr && toc.items.empty() && pending_ && pending_->packet.payload.size() == 1) {
    answered(now_ns);
    return on_toc_info(kind, info->count, info->crc, now_ns);
  }
  if (const auto* item = std::get_if<Item>(&down)) return on_toc_item(kind, item->item, now_ns);
  return {};
}

std::string TelemetryClient::plan_blocks() {
  block_commands_.clear();
  next_block_command_ = 0;
  motors_fields_.clear();
  power_fields_.clear();
  missing_.clear();
  sample_ = graph::RadioTelemetry{};
  std::vector<crtp::LogVariable> motors, power;
  for (const Group& g : groups()) {
    std::vector<const crtp::TocItem*> found;
    for (const Wanted& w : g.members) {
      const crtp::TocItem* item = log_toc_.find(w.name);
      if (item == nullptr) missing_.push_back(w.name);
      found.push_back(item);
    }
    if (std::find(found.begin(), found.end(), nullptr) != found.end()) continue;  // a group is sampled whole or not at all
    sample_.*g.present = true;
    for (std::size_t i = 0; i < g.members.size(); ++i) {
      (g.block == kMotorsBlock ? motors : power).push_back(crtp::LogVariable{g.members[i].fetch_as, 0, found[i]->id});
      (g.block == kMotorsBlock ? motors_fields_ : power_fields_).push_back({g.members[i].fetch_as, g.members[i].field});
    }
  }
  if (motors.empty() && power.empty()) {
    return "the vehicle logs none of the variables the telemetry reads (" + joined(missing_) + "; its log TOC has " +
           std::to_string(log_toc_.items.size()) + " variables)";
  }
  if (!motors.empty()) block_commands_.push_back(packet_of(crtp::LogCreateBlock{kMotorsBlock, motors}));
  if (!power.empty()) block_commands_.push_back(packet_of(crtp::LogCreateBlock{kPowerBlock, power}));
  if (!motors.empty()) block_commands_.push_back(packet_of(crtp::LogStartBlockV2{kMotorsBlock, static_cast<std::uint16_t>(p_.motors_period_ms)}));
  if (!power.empty()) block_commands_.push_back(packet_of(crtp::LogStartBlockV2{kPowerBlock, static_cast<std::uint16_t>(p_.power_period_ms)}));
  return {};
}

std::string TelemetryClient::check_required() const {
  std::vector<std::string> absent;
  for (const auto& name : p_.require) {
    if (log_toc_.find(name) == nullptr && param_toc_.find(name) == nullptr) absent.push_back(name);
  }
  for (const auto& [name, value] : p_.params) {
    if (param_toc_.find(name) == nullptr && std::find(absent.begin(), absent.end(), name) == absent.end()) absent.push_back(name);
  }
  if (absent.empty()) return {};
  return "the vehicle has no " + joined(absent) + " (required: telemetry.require and telemetry.params; its TOCs have " +
         std::to_string(log_toc_.items.size()) + " log variables and " + std::to_string(param_toc_.items.size()) + " params)";
}

std::vector<crtp::Packet> TelemetryClient::toc_done(crtp::TocKind kind, graph::StampNs now_ns) {
  crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  if (auto ok = crtp::check_toc(toc); !ok) {
    return fail("the vehicle's " + std::string(kind == crtp::TocKind::kLog ? "log" : "param") + " TOC: " + ok.error().message, now_ns);
  }
  const bool cached = kind == crtp::TocKind::kLog ? log_cached_ : param_cached_;
  if (!cached && !p_.toc_cache_dir.empty()) (void)crtp::TocCache(p_.toc_cache_dir).store(toc);  // a cache that cannot be written costs a download next time, no more
  toc_count_ = 0;
  if (kind == crtp::TocKind::kLog) {
    if (std::string why = plan_blocks(); !why.empty()) return fail(std::move(why), now_ns);
    phase_ = Phase::kParamToc;
    return ask(packet_of(crtp::ParamTocInfoRequest{}), now_ns);
  }
  if (std::string why = check_required(); !why.empty()) return fail(std::move(why), now_ns);
  values_.assign(param_toc_.items.size(), std::numeric_limits<double>::quiet_NaN());
  to_read_.clear();
  for (const auto& name : p_.read_params) {
    const crtp::TocItem* item = param_toc_.find(name);
    if (item == nullptr) {
      missing_.push_back(name);
    } else if (std::find(to_read_.begin(), to_read_.end(), item->id) == to_read_.end()) {
      to_read_.push_back(item->id);
    }
  }
  phase_ = Phase::kWritingParams;
  next_param_ = 0;
  return next_param(now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_param(graph::StampNs now_ns) {
  if (next_param_ >= p_.params.size()) {
    phase_ = Phase::kReadingParams;
    next_read_ = 0;
    return next_read(now_ns);
  }
  const auto& [name, value] = p_.params[next_param_];
  const crtp::TocItem* item = param_toc_.find(name);  // present: check_required() saw to it
  if ((item->type & crtp::param_type::kReadOnly) != 0) return fail("telemetry.params: " + name + " is read-only on the vehicle", now_ns);
  const auto type = crtp::param_var_type(item->type);
  if (!type) return fail("telemetry.params: " + name + " has a type byte this client does not know", now_ns);
  auto bytes = crtp::encode_var(*type, value, "telemetry.params." + name);
  if (!bytes) return fail(bytes.error().message, now_ns);
  return ask(packet_of(crtp::ParamWriteRequest{item->id, *bytes}), now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_read(graph::StampNs now_ns) {
  if (next_read_ < to_read_.size()) return ask(packet_of(crtp::ParamReadRequest{to_read_[next_read_]}), now_ns);
  table_changed_ = true;
  phase_ = Phase::kCreatingBlocks;
  return next_block_command(now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_block_command(graph::StampNs now_ns) {
  if (next_block_command_ >= block_commands_.size()) {
    phase_ = Phase::kStreaming;
    last_data_ns_ = now_ns;  // the silence counts from here
    connect_s_ = static_cast<double>(now_ns - started_ns_) * 1e-9;
    failures_in_a_row_ = 0;
    pending_.reset();
    return {};
  }
  return ask(block_commands_[next_block_command_], now_ns);
}

std::vector<crtp::Packet> TelemetryClient::on_packet(const crtp::Packet& packet, graph::StampNs now_ns) {
  const auto down = crtp::decode_downlink(packet);
  if (!down) return {};
  if (const auto* d = std::get_if<crtp::LogData>(&*down)) {
    on_data(*d, now_ns);
    return {};
  }
  if (const auto* u = std::get_if<crtp::ParamValueUpdated>(&*down); u != nullptr && !values_.empty()) {
    (void)store_value(u->id, u->value);  // the vehicle's own code changed it
    return {};
  }
  switch (phase_) {
    case Phase::kPlatform: return on_platform(*down, now_ns);
    case Phase::kReadingParams:
      if (const auto* r = std::get_if<crtp::ParamReadReply>(&*down);
          r != nullptr && pending_ && next_read_ < to_read_.size() && r->id == to_read_[next_read_]) {
        answered(now_ns);
        if (r->status == crtp::errc::kOk) (void)store_value(r->id, r->value);
        ++next_read_;
        return next_read(now_ns);
      }
      break;
    case Phase::kStreaming: return on_param_answer(*down, now_ns);
    case Phase::kResetting:
      if (const auto* r = std::get_if<crtp::LogControlReply>(&*down); r != nullptr && r->command == crtp::LogReset::kRoute.type) {
        answered(now_ns);
        phase_ = Phase::kLogToc;
        return ask(packet_of(crtp::LogTocInfoRequest{}), now_ns);
      }
      break;
    case Phase::kLogToc: return on_toc_answer<crtp::LogTocInfo, crtp::LogTocItem>(crtp::TocKind::kLog, *down, now_ns);
    case Phase::kParamToc: return on_toc_answer<crtp::ParamTocInfo, crtp::ParamTocItem>(crtp::TocKind::kParam, *down, now_ns);
    case Phase::kWritingParams:
      if (const auto* w = std::get_if<crtp::ParamWriteReply>(&*down); w != nullptr && pending_) {
        const auto request = crtp::decode<crtp::ParamWriteRequest>(pending_->packet);
        if (!request || w->id != request->id) break;
        if (!crtp::write_accepted(*request, *w)) {
          return fail("telemetry.params: the vehicle did not take " + p_.params[next_param_].first, now_ns);
        }
        answered(now_ns);
        (void)store_value(w->id, w->bytes);
        ++next_param_;
        return next_param(now_ns);
      }
      break;
    case Phase::kCreatingBlocks:
      if (const auto* r = std::get_if<crtp::LogControlReply>(&*down); r != nullptr && pending_) {
        // The command and its block: a late answer to an earlier try (another block's create, a start) is not this one's.
        const std::uint8_t asked = pending_->packet.payload.at(0);
        if (r->command != asked || r->block != pending_->packet.payload.at(1)) break;
        // A create sent again because its answer, not the request, was lost finds its block made: done all the same.
        const bool made_before = r->error == crtp::errc::kExists && pending_->retries > 0;
        if (r->error != crtp::errc::kOk && !made_before) {
          return fail("the vehicle refused log command " + std::to_string(asked) + " for block " + std::to_string(r->block) +
                          " (errno " + std::to_string(r->error) + ")",
                      now_ns);
        }
        answered(now_ns);
        ++next_block_command_;
        return next_block_command(now_ns);
      }
      break;
    default: break;
  }
  return {};
}

void TelemetryClient::on_data(const crtp::LogData& d, graph::StampNs now_ns) {
  if (phase_ != Phase::kStreaming && phase_ != Phase::kCreatingBlocks) return;
  const bool motors = d.block == kMotorsBlock && !motors_fields_.empty();
  const bool power = d.block == kPowerBlock && !power_fields_.empty();
  if (!motors && !power) return;
  const auto& fields = motors ? motors_fields_ : power_fields_;
  std::vector<crtp::VarType> types;
  for (const auto& f : fields) types.push_back(f.fetch_as);
  const auto v = crtp::unpack_log_values(types, d.values);
  if (!v) return;
  last_data_ns_ = now_ns;
  ++blocks_;
  for (std::size_t i = 0; i < fields.size(); ++i) set_field(sample_, fields[i].field, (*v)[i]);
  if (power) have_power_ = true;
  // A sample per motors block; per power block for a vehicle that logs none of the motors block's variables.
  if (motors || motors_fields_.empty()) emit(log_clock_.stamp(d.timestamp_ms, now_ns), d.timestamp_ms);
}

void TelemetryClient::emit(graph::StampNs stamp_ns, std::uint32_t timestamp_ms) {
  sample_.vehicle_id = vehicle_;
  sample_.stamp_ns = stamp_ns;
  sample_.log_timestamp_ms = timestamp_ms;
  sample_.blocks = blocks_;
  if (!power_fields_.empty() && !have_power_) return;  // the battery's first reading first
  if (ready_.size() >= kMaxQueued) {
    ready_.pop_front();
    ++dropped_;
  }
  ready_.push_back(sample_);
}

std::string TelemetryClient::describe(std::uint16_t id) const {
  const crtp::TocItem* item = param_toc_.by_id(id);
  const double v = id < values_.size() ? values_[id] : std::numeric_limits<double>::quiet_NaN();
  char b[48];
  std::snprintf(b, sizeof(b), "%.9g", v);
  return (item != nullptr ? item->full_name() : "param " + std::to_string(id)) + " = " + b;
}

std::optional<double> TelemetryClient::store_value(std::uint16_t id, std::span<const std::uint8_t> bytes) {
  const crtp::TocItem* item = param_toc_.by_id(id);
  if (item == nullptr || id >= values_.size()) return std::nullopt;
  const auto type = crtp::param_var_type(item->type);
  if (!type) return std::nullopt;
  const auto size = crtp::var_size(*type);
  if (bytes.size() < size) return std::nullopt;
  const auto v = crtp::decode_var(*type, bytes.first(size));  // a write's echo may carry more than the value
  if (!v) return std::nullopt;
  if (!(values_[id] == *v)) table_changed_ = true;  // NaN compares unequal: a first value changes the table
  values_[id] = *v;
  return *v;
}

void TelemetryClient::answer_op(bool accepted, std::string reason) {
  if (!op_) return;
  answers_.push_back({op_->request_id, accepted, std::move(reason)});
  op_.reset();
}

std::vector<crtp::Packet> TelemetryClient::request_param(ParamOp op, graph::StampNs now_ns) {
  if (phase_ != Phase::kStreaming) {
    answers_.push_back({op.request_id, false,
                        phase_ == Phase::kFailed ? "the vehicle is not connected: " + failure_
                        : phase_ == Phase::kOff  ? std::string("the vehicle's connect has not started")
                                                 : "the vehicle is still connecting (" + progress() + ")"});
    return {};
  }
  ops_.push_back(std::move(op));
  return next_op(now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_op(graph::StampNs now_ns) {
  while (!op_ && !pending_ && !ops_.empty()) {
    op_ = ops_.front();
    ops_.pop_front();
    const crtp::TocItem* item = param_toc_.find(op_->name);
    if (item == nullptr) {
      answer_op(false, "the vehicle has no param " + op_->name + " (pogo param list shows what it has)");
      continue;
    }
    if (!op_->write) return ask(packet_of(crtp::ParamReadRequest{item->id}), now_ns);
    if ((item->type & crtp::param_type::kReadOnly) != 0) {
      answer_op(false, op_->name + " is read-only on the vehicle");
      continue;
    }
    const auto type = crtp::param_var_type(item->type);
    if (!type) {
      answer_op(false, op_->name + " has a type byte this client does not know");
      continue;
    }
    auto bytes = crtp::encode_var(*type, op_->value, op_->name);
    if (!bytes) {
      answer_op(false, bytes.error().message + " (" + op_->name + " is " + crtp::var_type_name(*type) + ")");
      continue;
    }
    return ask(packet_of(crtp::ParamWriteRequest{item->id, *bytes}), now_ns);
  }
  return {};
}

std::vector<crtp::Packet> TelemetryClient::on_param_answer(const crtp::Downlink& down, graph::StampNs now_ns) {
  if (!op_ || !pending_) return {};
  if (const auto* r = std::get_if<crtp::ParamReadReply>(&down); r != nullptr && !op_->write) {
    const auto asked = crtp::decode<crtp::ParamReadRequest>(pending_->packet);
    if (!asked || asked->id != r->id) return {};
    answered(now_ns);
    if (r->status != crtp::errc::kOk || !store_value(r->id, r->value)) {
      answer_op(false, "the vehicle has no value for " + op_->name + " (errno " + std::to_string(r->status) + ")");
    } else {
      answer_op(true, describe(r->id));
    }
    return next_op(now_ns);
  }
  if (const auto* w = std::get_if<crtp::ParamWriteReply>(&down); w != nullptr && op_->write) {
    const auto request = crtp::decode<crtp::ParamWriteRequest>(pending_->packet);
    if (!request || w->id != request->id) return {};
    answered(now_ns);
    if (crtp::write_accepted(*request, *w)) {
      (void)store_value(w->id, w->bytes);
      answer_op(true, describe(w->id));
    } else {
      answer_op(false, "the vehicle did not take " + op_->name + " (its answer is not the write's echo)");
    }
    return next_op(now_ns);
  }
  return {};
}

std::vector<TelemetryClient::ParamAnswer> TelemetryClient::take_param_answers() {
  std::vector<ParamAnswer> out;
  out.swap(answers_);
  return out;
}

bool TelemetryClient::take_table_changed() {
  const bool changed = table_changed_;
  table_changed_ = false;
  return changed;
}

std::optional<graph::RadioTelemetry> TelemetryClient::take_sample() {
  if (ready_.empty()) return std::nullopt;
  auto out = ready_.front();
  ready_.pop_front();
  return out;
}

std::string TelemetryClient::problem() const {
  std::string out = phase_ == Phase::kFailed ? failure_
                    : missing_.empty()       ? std::string()
                                             : "the vehicle lacks " + joined(missing_) + ": telemetry goes on without them";
  if (out.size() > kProblemChars) out = out.substr(0, kProblemChars - 3) + "...";
  return out;
}

void TelemetryClient::describe_connect(graph::RadioLinkStatus& s) const {
  s.connect_phase = phase_;
  s.connect_attempts = static_cast<std::uint32_t>(attempts_);
  s.connect_failures = static_cast<std::uint32_t>(failures_);
  s.connect_s = connect_s_.value_or(-1.0);
  const bool reading_toc = phase_ == Phase::kLogToc || phase_ == Phase::kParamToc;
  const crtp::Toc& toc = phase_ == Phase::kLogToc ? log_toc_ : param_toc_;
  s.toc_items_read = reading_toc ? static_cast<std::uint16_t>(toc.items.size()) : 0;
  s.toc_items = reading_toc ? toc_count_ : 0;
  s.params_to_read = static_cast<std::uint16_t>(to_read_.size());
  s.params_read = static_cast<std::uint16_t>(phase_ == Phase::kReadingParams ? next_read_ : phase_ == Phase::kStreaming || phase_ == Phase::kCreatingBlocks ? to_read_.size() : 0);
  s.protocol_version = protocol_version_.value_or(-1);
  s.connect_problem = problem();
}

}  // namespace pogo::radio_bridge
