#include "pogo/radio_bridge/telemetry_client.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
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

// Each block's variables in packet order, fetched as these types (motor.m1..m4 are uint32 PWM of 0..65535 on the
// vehicle: two bytes carry them; 8 + 16 and 4 + 5 bytes, within the 26 of a block).
struct BlockVariable {
  const char* name;
  crtp::VarType fetch_as;
};
constexpr BlockVariable kMotorVariables[] = {
    {"motor.m1", crtp::VarType::kUint16},       {"motor.m2", crtp::VarType::kUint16},
    {"motor.m3", crtp::VarType::kUint16},       {"motor.m4", crtp::VarType::kUint16},
    {"stabilizer.roll", crtp::VarType::kFloat}, {"stabilizer.pitch", crtp::VarType::kFloat},
    {"stabilizer.yaw", crtp::VarType::kFloat},  {"stabilizer.thrust", crtp::VarType::kFloat}};
constexpr BlockVariable kPowerVariables[] = {{"pm.vbat", crtp::VarType::kFloat},     {"pm.state", crtp::VarType::kInt8},
                                             {"pm.batteryLevel", crtp::VarType::kUint8}, {"sys.canfly", crtp::VarType::kUint8},
                                             {"sys.isFlying", crtp::VarType::kUint8},    {"sys.isTumbled", crtp::VarType::kUint8}};

}  // namespace

void TelemetryParams::validate() const {
  if (motors_period_ms < 1 || motors_period_ms > 10) throw std::invalid_argument("telemetry.motors_period_ms must be 1..10 ms (>= 100 Hz)");
  if (power_period_ms < 10 || power_period_ms > 100) throw std::invalid_argument("telemetry.power_period_ms must be 10..100 ms (>= 10 Hz)");
  if (!(request_timeout_s > 0.0 && request_timeout_s <= 10.0)) throw std::invalid_argument("telemetry.request_timeout_s must be in (0, 10] s");
  if (max_retries < 0 || max_retries > 1000) throw std::invalid_argument("telemetry.max_retries must be 0..1000");
  for (const auto& [name, value] : params) {
    if (name.find('.') == std::string::npos) throw std::invalid_argument("telemetry.params: '" + name + "' is not group.name");
    if (!std::isfinite(value)) throw std::invalid_argument("telemetry.params." + name + " must be finite");
  }
}

TelemetryClient::TelemetryClient(const TelemetryParams& params, graph::VehicleId vehicle) : p_(params), vehicle_(vehicle) {
  p_.validate();
  log_toc_.kind = crtp::TocKind::kLog;
  param_toc_.kind = crtp::TocKind::kParam;
}

std::vector<crtp::Packet> TelemetryClient::ask(crtp::Packet p, graph::StampNs now_ns) {
  pending_ = Pending{p, now_ns, 0};
  return {std::move(p)};
}

std::vector<crtp::Packet> TelemetryClient::fail(std::string why) {
  if (op_) answer_op(false, "the link to the vehicle failed: " + why);
  phase_ = Phase::kFailed;
  failed_ns_ = pending_ ? pending_->sent_ns : last_data_ns_;
  failure_ = std::move(why);
  pending_.reset();
  return {};
}

std::vector<crtp::Packet> TelemetryClient::start(graph::StampNs now_ns) {
  if (op_) answer_op(false, "the link to the vehicle was connected again before the answer came");
  while (!ops_.empty()) {
    op_ = ops_.front();
    ops_.pop_front();
    answer_op(false, "the link to the vehicle was connected again before the request went out");
  }
  phase_ = Phase::kResetting;
  failure_.clear();
  log_toc_.items.clear();
  param_toc_.items.clear();
  values_.clear();
  table_changed_ = true;
  have_power_ = false;
  ready_.clear();
  log_clock_.reset();
  return ask(packet_of(crtp::LogReset{}), now_ns);
}

std::vector<crtp::Packet> TelemetryClient::tick(graph::StampNs now_ns) {
  if (phase_ == Phase::kStreaming && now_ns - last_data_ns_ > static_cast<graph::StampNs>(kSilenceS * 1e9)) {
    ++reconnects_;
    return start(now_ns);
  }
  if (phase_ == Phase::kFailed && now_ns - failed_ns_ > static_cast<graph::StampNs>(kRetryAfterS * 1e9)) {
    ++reconnects_;
    return start(now_ns);
  }
  if (!pending_) return {};
  const auto timeout_ns = static_cast<graph::StampNs>(p_.request_timeout_s * 1e9);
  if (now_ns - pending_->sent_ns < timeout_ns) return {};
  if (pending_->retries >= p_.max_retries && phase_ == Phase::kStreaming && op_) {
    pending_.reset();
    answer_op(false, "no answer from the vehicle after " + std::to_string(p_.max_retries + 1) + " tries");
    return next_op(now_ns);
  }
  if (pending_->retries >= p_.max_retries) {
    return fail(std::string("no answer from the vehicle to a ") + (pending_->packet.port == 5 ? "log" : "param") +
                " request (port " + std::to_string(pending_->packet.port) + ") after " + std::to_string(p_.max_retries + 1) +
                " tries");
  }
  ++pending_->retries;
  ++resends_;
  pending_->sent_ns = now_ns;
  return {pending_->packet};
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
  if (!item) return fail(std::string(kind == crtp::TocKind::kLog ? "log" : "param") + " TOC item " + std::to_string(toc.items.size()) +
                         " missing though the vehicle counts " + std::to_string(toc_count_));
  if (item->id != toc.items.size()) return {};  // an answer to an earlier try: wait for the one asked for
  pending_.reset();
  toc.items.push_back(*item);
  return next_toc_item(kind, now_ns);
}

template <class Info, class Item>
std::vector<crtp::Packet> TelemetryClient::on_toc_answer(crtp::TocKind kind, const crtp::Downlink& down, graph::StampNs now_ns) {
  const crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  // The info answers the one-byte info request; an item while the download runs.
  if (const auto* info = std::get_if<Info>(&down); info != nullptr && toc.items.empty() && pending_ && pending_->packet.payload.size() == 1) {
    pending_.reset();
    return on_toc_info(kind, info->count, info->crc, now_ns);
  }
  if (const auto* item = std::get_if<Item>(&down)) return on_toc_item(kind, item->item, now_ns);
  return {};
}

std::vector<crtp::Packet> TelemetryClient::toc_done(crtp::TocKind kind, graph::StampNs now_ns) {
  crtp::Toc& toc = kind == crtp::TocKind::kLog ? log_toc_ : param_toc_;
  if (auto ok = crtp::check_toc(toc); !ok) return fail("the vehicle's " + std::string(kind == crtp::TocKind::kLog ? "log" : "param") + " TOC: " + ok.error().message);
  const bool cached = kind == crtp::TocKind::kLog ? log_cached_ : param_cached_;
  if (!cached && !p_.toc_cache_dir.empty()) (void)crtp::TocCache(p_.toc_cache_dir).store(toc);  // a cache that cannot be written costs a download next time, no more
  if (kind == crtp::TocKind::kLog) {
    phase_ = Phase::kParamToc;
    return ask(packet_of(crtp::ParamTocInfoRequest{}), now_ns);
  }
  phase_ = Phase::kWritingParams;
  next_param_ = 0;
  return next_param(now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_read(graph::StampNs now_ns) {
  if (next_read_ < param_toc_.items.size()) {
    return ask(packet_of(crtp::ParamReadRequest{param_toc_.items[next_read_].id}), now_ns);
  }
  table_changed_ = true;
  // The blocks, now that the log TOC is known.
  block_commands_.clear();
  next_block_command_ = 0;
  motors_types_.clear();
  power_types_.clear();
  std::vector<crtp::LogVariable> motors, power;
  const auto add = [&](const BlockVariable& v, std::vector<crtp::LogVariable>& block, std::vector<crtp::VarType>& types) {
    const crtp::TocItem* item = log_toc_.find(v.name);
    if (item == nullptr) return false;
    block.push_back(crtp::LogVariable{v.fetch_as, 0, item->id});
    types.push_back(v.fetch_as);
    return true;
  };
  for (const BlockVariable& v : kMotorVariables) {
    if (!add(v, motors, motors_types_)) return fail(std::string("the vehicle has no log variable ") + v.name);
  }
  for (const BlockVariable& v : kPowerVariables) {
    if (!add(v, power, power_types_)) return fail(std::string("the vehicle has no log variable ") + v.name);
  }
  block_commands_.push_back(packet_of(crtp::LogCreateBlock{kMotorsBlock, motors}));
  block_commands_.push_back(packet_of(crtp::LogCreateBlock{kPowerBlock, power}));
  block_commands_.push_back(packet_of(crtp::LogStartBlockV2{kMotorsBlock, static_cast<std::uint16_t>(p_.motors_period_ms)}));
  block_commands_.push_back(packet_of(crtp::LogStartBlockV2{kPowerBlock, static_cast<std::uint16_t>(p_.power_period_ms)}));
  phase_ = Phase::kCreatingBlocks;
  return next_block_command(now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_param(graph::StampNs now_ns) {
  if (next_param_ >= p_.params.size()) {
    phase_ = Phase::kReadingParams;
    values_.assign(param_toc_.items.size(), std::numeric_limits<double>::quiet_NaN());
    next_read_ = 0;
    return next_read(now_ns);
  }
  const auto& [name, value] = p_.params[next_param_];
  const crtp::TocItem* item = param_toc_.find(name);
  if (item == nullptr) return fail("telemetry.params: the vehicle has no param " + name);
  if ((item->type & crtp::param_type::kReadOnly) != 0) return fail("telemetry.params: " + name + " is read-only on the vehicle");
  const auto type = crtp::param_var_type(item->type);
  if (!type) return fail("telemetry.params: " + name + " has a type byte this client does not know");
  auto bytes = crtp::encode_var(*type, value, "telemetry.params." + name);
  if (!bytes) return fail(bytes.error().message);
  return ask(packet_of(crtp::ParamWriteRequest{item->id, *bytes}), now_ns);
}

std::vector<crtp::Packet> TelemetryClient::next_block_command(graph::StampNs now_ns) {
  if (next_block_command_ >= block_commands_.size()) {
    phase_ = Phase::kStreaming;
    last_data_ns_ = now_ns;  // the silence counts from here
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
    case Phase::kReadingParams:
      if (const auto* r = std::get_if<crtp::ParamReadReply>(&*down);
          r != nullptr && pending_ && next_read_ < param_toc_.items.size() && r->id == param_toc_.items[next_read_].id) {
        pending_.reset();
        if (r->status == crtp::errc::kOk) (void)store_value(r->id, r->value);
        ++next_read_;
        return next_read(now_ns);
      }
      break;
    case Phase::kStreaming:
      return on_param_answer(*down, now_ns);
    case Phase::kResetting:
      if (const auto* r = std::get_if<crtp::LogControlReply>(&*down); r != nullptr && r->command == crtp::LogReset::kRoute.type) {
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
          return fail("telemetry.params: the vehicle did not take " + p_.params[next_param_].first);
        }
        pending_.reset();
        ++next_param_;
        return next_param(now_ns);
      }
      break;
    case Phase::kCreatingBlocks:
      if (const auto* r = std::get_if<crtp::LogControlReply>(&*down); r != nullptr && pending_) {
        const std::uint8_t asked = pending_->packet.payload.at(0);
        if (r->command != asked) break;
        if (r->error != crtp::errc::kOk) {
          return fail("the vehicle refused log command " + std::to_string(asked) + " for block " + std::to_string(r->block) +
                      " (errno " + std::to_string(r->error) + ")");
        }
        pending_.reset();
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
  last_data_ns_ = now_ns;
  if (d.block == kPowerBlock) {
    const auto v = crtp::unpack_log_values(power_types_, d.values);
    if (!v) return;
    ++blocks_;
    sample_.vbat_v = (*v)[0];
    sample_.power_state = graph::enum_from_int<graph::PowerState>(static_cast<long long>((*v)[1])).value_or(graph::PowerState::kBattery);
    sample_.battery_level_pct = static_cast<std::uint16_t>((*v)[2]);
    sample_.can_fly = (*v)[3] != 0.0;
    sample_.is_flying = (*v)[4] != 0.0;
    sample_.is_tumbled = (*v)[5] != 0.0;
    have_power_ = true;
    return;
  }
  if (d.block != kMotorsBlock) return;
  const auto v = crtp::unpack_log_values(motors_types_, d.values);
  if (!v) return;
  ++blocks_;
  for (std::size_t i = 0; i < 4; ++i) sample_.motor_pwm[i] = static_cast<std::uint16_t>((*v)[i]);
  sample_.roll_rad = (*v)[4] * kDegToRad;
  sample_.pitch_rad = -(*v)[5] * kDegToRad;  // the firmware logs the legacy, inverted pitch
  sample_.yaw_rad = (*v)[6] * kDegToRad;
  sample_.thrust_pwm = (*v)[7];
  sample_.vehicle_id = vehicle_;
  sample_.stamp_ns = log_clock_.stamp(d.timestamp_ms, now_ns);
  sample_.log_timestamp_ms = d.timestamp_ms;
  sample_.blocks = blocks_;
  if (!have_power_) return;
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
  const auto v = crtp::decode_var(*type, bytes);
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
                                                 : std::string("the vehicle is still connecting (its TOCs and params are being read)")});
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
    pending_.reset();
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
    pending_.reset();
    if (crtp::write_accepted(*request, *w)) {
      (void)store_value(w->id, w->bytes);
      answer_op(true, describe(w->id));
    } else if (w->bytes.size() == request->value.size() && store_value(w->id, w->bytes)) {
      // The firmware echoes the value it kept when it did not take the one asked for (a limit of the param).
      answer_op(false, "the vehicle kept " + describe(w->id));
    } else {
      answer_op(false, "the vehicle did not take " + op_->name);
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

}  // namespace pogo::radio_bridge
