#include "param_service.hpp"

#include <cmath>
#include <cstdio>

#include "pogo/crtp/param.hpp"
#include "pogo/msg/convert.hpp"

namespace pogo::radio_bridge {
namespace {

std::string describe(const msg::ParamRequest& m) {
  if (m.action() == msg::PARAM_READ) return "param read " + m.name().to_string();
  char b[48];
  std::snprintf(b, sizeof(b), " = %.9g", m.value());
  return "param write " + m.name().to_string() + b;
}

graph::VehicleParams table_of(graph::VehicleId id, const TelemetryClient& client, std::int64_t now_ns) {
  graph::VehicleParams t;
  t.vehicle_id = id;
  t.stamp_ns = now_ns;
  t.param_toc_crc = client.param_toc().crc;
  t.log_toc_crc = client.log_toc().crc;
  const auto& values = client.param_values();
  for (const crtp::TocItem& item : client.param_toc().items) {
    const auto type = crtp::param_var_type(item.type);
    if (!type) continue;  // a type byte no firmware defines: nothing a tool could read or write
    // A value the vehicle has not reported (or holds as NaN) is listed as not read: the table holds what it reported.
    const bool read = item.id < values.size() && std::isfinite(values[item.id]);
    t.params.push_back({item.full_name(), crtp::var_type_name(*type), (item.type & crtp::param_type::kReadOnly) != 0, read, read ? values[item.id] : 0.0});
  }
  for (const crtp::TocItem& item : client.log_toc().items) {
    const auto type = crtp::log_var_type(item.type);
    t.log_variables.push_back({item.full_name(), type ? crtp::var_type_name(*type) : "unknown"});
  }
  return t;
}

}  // namespace

ParamService::ParamService(service::ServiceContext& ctx)
    : ctx_(ctx),
      requests_(ctx.participant, dds::kParamRequestTopic),
      tables_(ctx.participant, dds::kParamsTopic),
      replies_(ctx.participant, ctx.name, ctx.log) {}

void ParamService::take_requests(std::int64_t now_ns, const ClientOf& client_of, const Send& send) {
  for (const auto& m : requests_.take_all()) {
    const service::Request r{m.request_id(), m.vehicle_id(), m.requester().to_string(), describe(m)};
    if (!replies_.begin(r, now_ns)) continue;
    TelemetryClient* client = client_of(m.vehicle_id());
    if (client == nullptr) {
      ++ctx_.status.rejected;
      replies_.finish(r, {false, "vehicle " + std::to_string(m.vehicle_id()) + " has no link on this radio bridge, or its telemetry is off"}, now_ns);
      continue;
    }
    if (m.action() != msg::PARAM_READ && m.action() != msg::PARAM_WRITE) {
      replies_.finish(r, {false, "unknown param action " + std::to_string(static_cast<int>(m.action()))}, now_ns);
      continue;
    }
    if (!std::isfinite(m.value())) {
      ++ctx_.status.rejected;
      replies_.finish(r, {false, "the value must be finite"}, now_ns);
      continue;
    }
    // A client that does not number its requests (id 0) gets an id of ours for the answer to find its way back.
    const std::uint64_t key = r.request_id != 0 ? r.request_id : (0x8000000000000000ULL | ++unnumbered_);
    in_progress_[key] = r;
    send(m.vehicle_id(), client->request_param({key, m.action() == msg::PARAM_WRITE, m.name().to_string(), m.value()}, now_ns));
  }
}

void ParamService::after(graph::VehicleId id, TelemetryClient& client, std::int64_t now_ns) {
  for (const auto& a : client.take_param_answers()) {
    const auto it = in_progress_.find(a.request_id);
    if (it == in_progress_.end()) continue;
    replies_.finish(it->second, {a.accepted, a.reason}, now_ns);
    in_progress_.erase(it);
  }
  if (client.phase() == TelemetryClient::Phase::kStreaming && client.take_table_changed()) {
    if (!tables_.write(msg::to_msg(table_of(id, client, now_ns)))) {
      ctx_.status.error("vehicle " + std::to_string(id) + ": the param table could not be written");
    }
  }
}

}  // namespace pogo::radio_bridge
