#include "pogo/controller/battery_guard.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "pogo/config/validated.hpp"

namespace pogo::controller {
namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string volts(const char* what, double v) {
  char b[96];
  std::snprintf(b, sizeof(b), "%s %.2f V", what, v);
  return b;
}

}  // namespace

void BatteryParams::validate() const {
  if (!positive(max_age_s) || max_age_s > 10.0) throw std::invalid_argument("battery.max_age_s must be in (0, 10] s");
  if (!positive(filter_s) || filter_s > 30.0) throw std::invalid_argument("battery.filter_s must be in (0, 30] s");
  for (const auto& [key, v] : {std::pair{"takeoff_min_v", takeoff_min_v}, {"land_below_v", land_below_v}, {"stop_below_v", stop_below_v}}) {
    if (!std::isfinite(v) || v < 2.5 || v > 4.35) {
      throw std::invalid_argument(std::string("battery.") + key + " must be in [2.5, 4.35] V (a 1S LiPo)");
    }
  }
  if (!(takeoff_min_v > land_below_v && land_below_v > stop_below_v)) {
    throw std::invalid_argument("battery: need takeoff_min_v > land_below_v > stop_below_v (the sag under load lies between "
                                "the first two)");
  }
}

BatteryGuard::BatteryGuard(const BatteryParams& p)
    : p_(config::validated(p)), max_age_ns_(graph::to_ns(p_.max_age_s)) {}

void BatteryGuard::on_telemetry(const graph::RadioTelemetry& t, graph::StampNs now_ns) {
  if (!t.has_vbat) {  // the firmware logs no pm.vbat: a sample, but no reading
    without_vbat_ = true;
    arrived_without_ns_ = now_ns;
    return;
  }
  if (!std::isfinite(t.vbat_v) || t.vbat_v < 0.0 || (last_ns_ && t.stamp_ns <= *last_ns_)) {
    ++ignored_;
    return;
  }
  without_vbat_ = false;
  // A first reading, or one after a gap (the link came back), starts the filter afresh rather than from old news.
  if (!last_ns_ || graph::diff_ns(t.stamp_ns, *last_ns_) > max_age_ns_) {
    filtered_v_ = t.vbat_v;
  } else {
    const double dt_s = 1e-9 * static_cast<double>(graph::diff_ns(t.stamp_ns, *last_ns_));
    filtered_v_ += (1.0 - std::exp(-dt_s / p_.filter_s)) * (t.vbat_v - filtered_v_);
  }
  last_ns_ = t.stamp_ns;
  arrived_ns_ = now_ns;
  last_v_ = t.vbat_v;
  state_ = t.has_power_state ? t.power_state : graph::PowerState::kBattery;
}

bool BatteryGuard::fresh(graph::StampNs now_ns) const {
  return arrived_ns_ && graph::diff_ns(now_ns, *arrived_ns_) <= max_age_ns_;
}

std::optional<double> BatteryGuard::filtered_v(graph::StampNs now_ns) const {
  if (!fresh(now_ns)) return std::nullopt;
  return filtered_v_;
}

std::string BatteryGuard::describe() const {
  return volts("battery", filtered_v_) + " (filtered over battery.filter_s; " + volts("last reading", last_v_) + ", pm.state " +
         std::string(graph::enum_label(state_)) + ")";
}

std::string BatteryGuard::takeoff_refusal(graph::StampNs now_ns) const {
  if (!p_.enabled) return {};
  if (without_vbat_ && arrived_without_ns_ && graph::diff_ns(now_ns, *arrived_without_ns_) <= max_age_ns_) {
    return std::string(kNoBatteryVoltage) + ": its telemetry has no pm.vbat (a firmware built without the power manager, "
           "as the CrazySim SITL); to fly it without battery rules set battery.enabled: false in the controller's parameters";
  }
  if (!fresh(now_ns)) {
    if (!p_.require_telemetry) return {};
    return last_ns_ ? "no battery reading for more than battery.max_age_s (pogo/radio/telemetry stopped)"
                    : std::string(kNoBatteryReadingYet) + " (pogo/radio/telemetry: is the radio bridge's telemetry on?)";
  }
  switch (state_) {
    case graph::PowerState::kLow: return "the vehicle reports low power: " + describe();
    case graph::PowerState::kShutDown: return "the vehicle is shutting down (critical battery): " + describe();
    case graph::PowerState::kCharging:
    case graph::PowerState::kCharged: return "the vehicle is on its charger: " + describe();
    case graph::PowerState::kBattery: break;
  }
  if (filtered_v_ < p_.takeoff_min_v) {
    char b[64];
    std::snprintf(b, sizeof(b), " is below battery.takeoff_min_v %.2f V", p_.takeoff_min_v);
    return describe() + b + ": charge or change the battery";
  }
  return {};
}

BatteryVerdict BatteryGuard::in_flight(graph::StampNs now_ns) const {
  if (!p_.enabled || !fresh(now_ns)) return {};
  char b[64];
  if (state_ == graph::PowerState::kShutDown) return {BatteryVerdict::Action::kStop, "the vehicle is shutting down: " + describe()};
  if (filtered_v_ <= p_.stop_below_v) {
    std::snprintf(b, sizeof(b), " at or below battery.stop_below_v %.2f V", p_.stop_below_v);
    return {BatteryVerdict::Action::kStop, "battery critical: " + describe() + b};
  }
  if (state_ == graph::PowerState::kLow) return {BatteryVerdict::Action::kLand, "the vehicle reports low power: " + describe()};
  if (filtered_v_ <= p_.land_below_v) {
    std::snprintf(b, sizeof(b), " at or below battery.land_below_v %.2f V", p_.land_below_v);
    return {BatteryVerdict::Action::kLand, "battery low: " + describe() + b};
  }
  return {};
}

}  // namespace pogo::controller
