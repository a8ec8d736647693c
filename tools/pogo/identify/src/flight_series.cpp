#include "pogo/identify/flight_series.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace pogo::identify {

std::vector<report::VehicleId> vehicles_in(const report::Recording& rec) {
  std::set<report::VehicleId> ids;
  for (const auto& p : rec.poses) ids.insert(p.vehicle_id);
  return {ids.begin(), ids.end()};
}

namespace {

struct Timed {
  report::StampNs t_ns;
  std::size_t index;
};

// Recorded in log order: sorts by the sample's own stamp, drops repeats of one stamp (a sample recorded twice).
template <class Sample, class Stamp>
std::vector<Timed> by_stamp(const std::vector<Sample>& all, report::VehicleId vehicle, Stamp stamp) {
  std::vector<Timed> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].vehicle_id != vehicle) continue;
    const auto t = stamp(all[i]);
    if (t > 0) out.push_back({t, i});
  }
  std::stable_sort(out.begin(), out.end(), [](const Timed& a, const Timed& b) { return a.t_ns < b.t_ns; });
  out.erase(std::unique(out.begin(), out.end(), [](const Timed& a, const Timed& b) { return a.t_ns == b.t_ns; }), out.end());
  return out;
}

}  // namespace

FlightSeries extract_series(const report::Recording& rec, report::VehicleId vehicle, const std::string& name,
                            const SeriesOptions& options, const crazyflie::ThrustCurve& curve) {
  FlightSeries s;
  s.name = name;
  s.vehicle_id = vehicle;
  const auto latency_ns = static_cast<report::StampNs>(std::llround(options.assumed_mocap_latency_s * 1e9));
  bool all_from_source = true;
  const auto exposure = [&](const graph::MocapPose& p) -> report::StampNs {
    if (!p.tracking_valid) return 0;
    if (p.time.mocap_source_ns != 0) return p.time.mocap_source_ns;
    all_from_source = false;
    return p.time.mocap_stamp_ns != 0 ? p.time.mocap_stamp_ns - latency_ns : p.time.stamp_ns - latency_ns;
  };
  const auto poses = by_stamp(rec.poses, vehicle, exposure);
  if (poses.size() < 60) {
    throw std::invalid_argument(name + ": vehicle " + std::to_string(vehicle) + " has " + std::to_string(poses.size()) +
                                " tracked poses; at least 60 (1 s of mocap) are needed");
  }
  s.exposure_from_source = all_from_source;
  s.origin_ns = poses.front().t_ns;
  const auto seconds = [&](report::StampNs t) { return static_cast<double>(t - s.origin_ns) * 1e-9; };
  for (const Timed& t : poses) {
    const graph::MocapPose& p = rec.poses[t.index];
    s.pose_t_s.push_back(seconds(t.t_ns));
    s.position_m.push_back(p.position_m);
    s.up_cosine.push_back((p.attitude.normalized() * Eigen::Vector3d::UnitZ()).z());
  }
  for (const Timed& t : by_stamp(rec.commands, vehicle, [](const graph::ControlCommand& c) { return c.time.stamp_ns; })) {
    const graph::ControlCommand& c = rec.commands[t.index];
    const bool thrusting = c.kind == graph::CommandKind::kFly || c.kind == graph::CommandKind::kSafeLevel;
    s.command_t_s.push_back(seconds(t.t_ns));
    s.command_thrust_n.push_back(thrusting && std::isfinite(c.thrust_n) ? std::max(c.thrust_n, 0.0) : 0.0);
  }
  if (s.command_t_s.empty()) throw std::invalid_argument(name + ": vehicle " + std::to_string(vehicle) + " has no command");
  if (options.use_telemetry) {
    for (const Timed& t : by_stamp(rec.telemetry, vehicle, [](const graph::RadioTelemetry& r) { return r.stamp_ns; })) {
      const graph::RadioTelemetry& r = rec.telemetry[t.index];
      if (!r.has_motors || !r.has_thrust) continue;
      double sum = 0.0;
      for (const auto pwm : r.motor_pwm) sum += curve.motor_thrust_n(pwm);
      s.telemetry_t_s.push_back(seconds(t.t_ns));
      s.motor_sum_n.push_back(sum);
      s.base_n.push_back(4.0 * curve.motor_thrust_n(r.thrust_pwm));
    }
  }
  return s;
}

}  // namespace pogo::identify
