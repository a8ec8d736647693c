#include "scale_figures.hpp"

#include "latency_figures.hpp"

#include <algorithm>
#include <cstdio>

namespace pogo::bench {
namespace {

report::LatencySummary latency_from(const nlohmann::json& j) {
  return {j.at("samples").get<std::size_t>(), j.at("p50_us").get<double>(), j.at("p99_us").get<double>(), j.at("max_us").get<double>()};
}

}  // namespace

ScaleFigures scale_figures(const ScaleInput& in, const std::vector<service::HopStamps>& rows) {
  ScaleFigures f;
  f.vehicles = in.vehicles;
  f.flown = in.flown;
  f.window_s = 1e-9 * static_cast<double>(in.to_ns - in.from_ns);
  for (const ProcessCpu& p : in.cpu) {
    const double pct = f.window_s > 0.0 ? 100.0 * (p.end_s - p.start_s) / f.window_s : 0.0;
    f.cpu_percent[p.name] += pct;
    if (p.name != in.tool) f.graph_cpu_percent += pct;
  }
  std::vector<std::uint32_t> e2e, pose, state, command, send, last;
  // (frame number, its stamp) -> the last command's send: several emulators number their frames alike.
  std::map<std::pair<std::uint32_t, std::int64_t>, std::int64_t> frames;
  std::map<graph::VehicleId, std::vector<std::uint32_t>> by_vehicle;
  for (const auto& r : rows) {
    if (r.mocap_ns == 0 || r.kind != graph::CommandKind::kFly || r.mocap_ns < in.from_ns || r.mocap_ns > in.to_ns) continue;
    e2e.push_back(to_us(r.mocap_ns, r.sent_ns));
    pose.push_back(to_us(r.mocap_ns, r.state_ns));
    state.push_back(to_us(r.state_ns, r.command_ns));
    command.push_back(to_us(r.command_ns, r.received_ns));
    send.push_back(to_us(r.received_ns, r.sent_ns));
    auto [it, fresh] = frames.try_emplace({r.mocap_frame, r.mocap_ns}, r.sent_ns);
    if (!fresh) it->second = std::max(it->second, r.sent_ns);
    by_vehicle[r.vehicle].push_back(r.mocap_frame);
  }
  for (const auto& [frame, sent] : frames) last.push_back(to_us(frame.second, sent));
  f.end_to_end = report::summarize_latency(e2e);
  f.pose_hop = report::summarize_latency(pose);
  f.state_hop = report::summarize_latency(state);
  f.command_hop = report::summarize_latency(command);
  f.send = report::summarize_latency(send);
  f.last_of_frame = report::summarize_latency(last);
  std::vector<double> rates;
  for (auto& [vehicle, numbers] : by_vehicle) {
    std::sort(numbers.begin(), numbers.end());
    numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
    f.lost_commands += (numbers.back() - numbers.front() + 1) - numbers.size();
    rates.push_back(f.window_s > 0.0 ? static_cast<double>(numbers.size()) / f.window_s : 0.0);
  }
  f.vehicles_commanded = static_cast<int>(rates.size());
  if (!rates.empty()) {
    std::sort(rates.begin(), rates.end());
    f.min_rate_hz = rates.front();
    f.median_rate_hz = rates[rates.size() / 2];
  }
  return f;
}

nlohmann::ordered_json to_json(const ScaleFigures& f) {
  nlohmann::ordered_json j;
  j["vehicles"] = f.vehicles;
  j["flown"] = f.flown;
  j["window_s"] = f.window_s;
  j["graph_cpu_percent"] = f.graph_cpu_percent;
  j["cpu_percent"] = f.cpu_percent;
  j["end_to_end"] = to_json(f.end_to_end);
  j["last_of_frame"] = to_json(f.last_of_frame);
  j["pose_hop"] = to_json(f.pose_hop);
  j["state_hop"] = to_json(f.state_hop);
  j["command_hop"] = to_json(f.command_hop);
  j["send"] = to_json(f.send);
  j["min_rate_hz"] = f.min_rate_hz;
  j["median_rate_hz"] = f.median_rate_hz;
  j["lost_commands"] = f.lost_commands;
  j["vehicles_commanded"] = f.vehicles_commanded;
  return j;
}

ScaleFigures scale_figures_from_json(const nlohmann::json& j) {
  ScaleFigures f;
  f.vehicles = j.at("vehicles").get<int>();
  f.flown = j.at("flown").get<int>();
  f.window_s = j.at("window_s").get<double>();
  f.graph_cpu_percent = j.at("graph_cpu_percent").get<double>();
  f.cpu_percent = j.at("cpu_percent").get<std::map<std::string, double>>();
  f.end_to_end = latency_from(j.at("end_to_end"));
  f.last_of_frame = latency_from(j.at("last_of_frame"));
  f.pose_hop = latency_from(j.at("pose_hop"));
  f.state_hop = latency_from(j.at("state_hop"));
  f.command_hop = latency_from(j.at("command_hop"));
  f.send = latency_from(j.at("send"));
  f.min_rate_hz = j.at("min_rate_hz").get<double>();
  f.median_rate_hz = j.at("median_rate_hz").get<double>();
  f.lost_commands = j.at("lost_commands").get<std::size_t>();
  f.vehicles_commanded = j.at("vehicles_commanded").get<int>();
  return f;
}

std::string format_scale_table(const std::vector<ScaleFigures>& runs) {
  std::string out;
  char b[512];
  const auto add = [&](int n) { out.append(b, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof b) - 1))); };
  add(std::snprintf(b, sizeof b, "%8s %7s %9s %13s %13s %25s %17s %12s\n", "vehicles", "flown", "graph CPU", "e2e p50/p99",
                    "last p50/p99", "hops p50 pose/state/cmd/send", "rate min/median", "lost cmds"));
  for (const ScaleFigures& f : runs) {
    add(std::snprintf(b, sizeof b, "%8d %3d/%-3d %8.0f%% %6.2f/%6.2f %6.2f/%6.2f %6.2f/%.2f/%.2f/%.2f ms %7.1f/%5.1f Hz %12zu\n", f.vehicles,
                      f.flown, f.vehicles, f.graph_cpu_percent, 1e-3 * f.end_to_end.p50_us, 1e-3 * f.end_to_end.p99_us,
                      1e-3 * f.last_of_frame.p50_us, 1e-3 * f.last_of_frame.p99_us, 1e-3 * f.pose_hop.p50_us, 1e-3 * f.state_hop.p50_us,
                      1e-3 * f.command_hop.p50_us, 1e-3 * f.send.p50_us, f.min_rate_hz, f.median_rate_hz, f.lost_commands));
  }
  add(std::snprintf(b, sizeof b, "CPU per process, %% of one core:\n"));
  for (const ScaleFigures& f : runs) {
    std::string line;
    for (const auto& [name, pct] : f.cpu_percent) {
      char c[96];
      std::snprintf(c, sizeof c, "  %s %.1f", name.c_str(), pct);
      line += c;
    }
    add(std::snprintf(b, sizeof b, "%8d:%s\n", f.vehicles, line.c_str()));
  }
  return out;
}

}  // namespace pogo::bench
