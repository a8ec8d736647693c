#include "pogo/emulator/vehicle_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pogo/config/validated.hpp"
#include "pogo/emulator/seeds.hpp"

namespace pogo::emulator {
namespace {

constexpr std::uint64_t kPlantStream = 0;
constexpr std::uint64_t kFirmwareStream = 1;
constexpr std::uint64_t kLinkStream = 2;
constexpr double kStepS = static_cast<double>(VehicleSim::kStepNs) * 1e-9;

}  // namespace

std::vector<crtp::Packet> VehicleSim::take_downlink() {
  if (faults_.radio_blackout) {
    crazyflie_.take_downlink();  // lost, as every packet is in a blackout
    return {};
  }
  return crazyflie_.take_downlink();
}

void StandParams::validate() const {
  if (!(std::isfinite(capture_radius_m) && capture_radius_m > 0.0 && capture_radius_m <= 0.2)) {
    throw std::invalid_argument("stand.capture_radius_m must be in (0, 0.2] m");
  }
  if (!(std::isfinite(max_arrival_speed_mps) && max_arrival_speed_mps > 0.0 && max_arrival_speed_mps <= 5.0)) {
    throw std::invalid_argument("stand.max_arrival_speed_mps must be in (0, 5] m/s");
  }
  if (!(restitution >= 0.0 && restitution <= 1.0)) throw std::invalid_argument("stand.restitution must be in [0, 1]");
}

void VehicleConfig::validate() const {
  const std::string who = "vehicle " + std::to_string(id) + ": ";
  if (!start_m.allFinite() || !(start_m.z() > 0.0)) {
    throw std::invalid_argument(who + "start_m must be finite and above the ground");
  }
  if (!std::isfinite(start_yaw_rad)) throw std::invalid_argument(who + "start_yaw_rad must be finite");
  try {
    stand.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  gains.validate();
  battery.validate();
  firmware.validate();
}

VehicleSim::VehicleSim(const VehicleConfig& config, const model::QuadParams& vehicle, StampNs start_ns)
    : config_(pogo::config::validated(config)),
      vehicle_(vehicle),
      plant_(vehicle, config.integrator, derive_seed(config.seed, kPlantStream)),
      crazyflie_(vehicle, config.gains, derive_seed(config.seed, kFirmwareStream), config.battery, start_ns, config.firmware),
      loss_rng_(derive_seed(config.seed, kLinkStream)),
      now_ns_(start_ns),
      on_stand_(config.stand.enabled),
      energy_(vehicle.power) {
  try {
    plant_.reset(start_state());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("vehicle " + std::to_string(config_.id) + ": start_m: " + e.what());
  }
}

model::RigidState VehicleSim::start_state() const {
  model::RigidState s;
  s.position_m = config_.start_m;
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(config_.start_yaw_rad, Eigen::Vector3d::UnitZ()));
  return s;
}

std::vector<crtp::Packet> VehicleSim::receive(const crtp::Packet& packet, StampNs t_ns) {
  if (faults_.radio_blackout) {
    ++stats_.blacked_out;
    return {};
  }
  if (faults_.receive_loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(loss_rng_) < faults_.receive_loss) {
    ++stats_.receive_lost;
    return {};
  }
  if (t_ns < now_ns_) ++stats_.late_packets;
  advance_to(t_ns);
  auto out = crazyflie_.receive(packet, now_ns_);
  if (crtp::is_null(packet)) out.push_back(crtp::null_packet());
  return out;
}

void VehicleSim::set_faults(const VehicleFaults& faults) {
  if (!(faults.receive_loss >= 0.0 && faults.receive_loss < 1.0)) throw std::invalid_argument("receive_loss must be in [0, 1)");
  faults_ = faults;
}

void VehicleSim::advance_to(StampNs now_ns) {
  while (now_ns - now_ns_ >= kStepNs) step();
}

void VehicleSim::step() {
  const model::RigidState truth = plant_.state();
  // What the accelerometer feels: on the stand, the stand carrying the weight; else the plant's forces but gravity.
  const Eigen::Vector3d specific_force = on_stand_ ? Eigen::Vector3d(truth.attitude.conjugate() * Eigen::Vector3d(0.0, 0.0, vehicle_.gravity_mps2))
                                                   : plant_.specific_force_mps2(truth);
  Eigen::Vector4d command = crazyflie_.tick(now_ns_, truth, specific_force).force_n;
  for (int i = 0; i < 4; ++i) {
    if (faults_.motor_failed[static_cast<std::size_t>(i)]) command[i] = 0.0;
  }
  const double weight_n = vehicle_.mass_kg * vehicle_.gravity_mps2;
  // On the stand the rotors give what they give in flight: thrust_scale times the curve's force (plant_ applies it).
  if (on_stand_ && vehicle_.thrust_scale * command.sum() > weight_n) on_stand_ = false;
  if (on_stand_) {
    rotor_force_n_ = vehicle_.thrust_scale * command;  // spinning on the stand: the energy is spent all the same
  } else {
    plant_.step(command, kStepS);
    rotor_force_n_ = plant_.rotor_forces_n();
    if (config_.stand.enabled) meet_stand(truth);
  }
  energy_.add(rotor_force_n_, kStepS);
  now_ns_ += kStepNs;
}

double VehicleSim::foot_z_m(const model::RigidState& s) const {
  return s.position_m.z() - vehicle_.pogo.rest_length_m * (s.attitude * Eigen::Vector3d::UnitZ()).z();
}

void VehicleSim::meet_stand(const model::RigidState& before) {
  if (plant_.contact().in_contact || plant_.crashed()) return;
  const double rim_z = config_.start_m.z() - vehicle_.pogo.rest_length_m;
  const model::RigidState now = plant_.state();
  const Eigen::Vector3d b3 = now.attitude * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d foot = now.position_m - vehicle_.pogo.rest_length_m * b3;
  // At the rim counts as above it: a vehicle just freed from the cup (its command over the weight, the rotors' noise
  // under it) sinks from the rim itself, and the cup keeps it.
  if (!(foot_z_m(before) >= rim_z && foot.z() < rim_z)) return;
  const double off_centre_m = (foot.head<2>() - config_.start_m.head<2>()).norm();
  const double tilt_deg = std::acos(std::clamp(b3.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  const double arrival_mps = -now.velocity_mps.z();
  char said[200];
  if (off_centre_m > config_.stand.capture_radius_m || b3.z() < std::cos(kMaxCaptureTilt)) {
    if (off_centre_m > kNearStandM) return;  // flying elsewhere (a bounce on the floor beside it), not a miss
    ++stats_.stand_misses;
    std::snprintf(said, sizeof said, "the foot passed beside its stand: %.3f m off its centre (caught within %.3f m), tilted %.1f deg, at %.2f m/s",
                  off_centre_m, config_.stand.capture_radius_m, tilt_deg, arrival_mps);
    stand_events_.emplace_back(said);
    return;
  }
  model::RigidState next = now;
  if (arrival_mps > config_.stand.max_arrival_speed_mps) {
    ++stats_.stand_bounces;
    std::snprintf(said, sizeof said, "the foot bounced out of its stand: %.2f m/s down (caught up to %.2f m/s), %.3f m off its centre",
                  arrival_mps, config_.stand.max_arrival_speed_mps, off_centre_m);
    stand_events_.emplace_back(said);
    next.velocity_mps.z() = config_.stand.restitution * arrival_mps;
    next.position_m.z() = rim_z + vehicle_.pogo.rest_length_m * b3.z();  // the foot back on the rim, going up
    plant_.place(next);
    return;
  }
  if (!last_catch_said_ns_ || now_ns_ - *last_catch_said_ns_ >= kResaidCatchNs) {
    std::snprintf(said, sizeof said, "caught by its stand: %.2f m/s down, %.3f m off its centre, tilted %.1f deg", arrival_mps,
                  off_centre_m, tilt_deg);
    stand_events_.emplace_back(said);
    last_catch_said_ns_ = now_ns_;
  }
  ++stats_.stand_captures;
  const Eigen::Vector3d heading = now.attitude * Eigen::Vector3d::UnitX();
  next = start_state();
  next.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(heading.y(), heading.x()), Eigen::Vector3d::UnitZ()));
  plant_.place(next);
  on_stand_ = true;
}

std::vector<std::string> VehicleSim::take_stand_events() {
  std::vector<std::string> out;
  out.swap(stand_events_);
  return out;
}

void VehicleSim::reset() {
  plant_.reset(start_state());
  // A power cycle restarts the firmware (its params at their defaults or stored values, no log blocks, no lock) but
  // keeps the battery's charge and what the EEPROM holds.
  BatteryParams battery = config_.battery;
  battery.initial_charge = crazyflie_.battery().charge();
  crazyflie_ = Crazyflie(vehicle_, config_.gains, derive_seed(config_.seed, kFirmwareStream), battery, now_ns_, config_.firmware,
                         crazyflie_.non_volatile());
  on_stand_ = config_.stand.enabled;
  rotor_force_n_.setZero();
  energy_ = control::EnergyMeter(vehicle_.power);
  ++stats_.resets;
}

std::string VehicleSim::reset_refusal() const {
  // One percent of the weight: what the motor lag leaves a few time constants after a stop is far below it, the
  // idling motors of a bounce's descent (about 10 % of the weight) far above.
  const double lift_n = rotor_force_n_.sum();
  if (on_stand_ || lift_n <= 0.01 * vehicle_.mass_kg * vehicle_.gravity_mps2) return {};
  char why[160];
  std::snprintf(why, sizeof why, "vehicle %u is flying (its rotors lift %.3f N): land or stop it first", config_.id, lift_n);
  return why;
}

void VehicleSim::push(const Eigen::Vector3d& delta_v_mps_world, const Eigen::Vector3d& delta_w_radps_body) {
  plant_.apply_impulse(delta_v_mps_world, delta_w_radps_body);
  on_stand_ = false;  // knocked off the stand
  ++stats_.pushes;
}

VehicleTruth VehicleSim::truth() const {
  VehicleTruth t;
  t.vehicle_id = config_.id;
  t.stamp_ns = now_ns_;
  t.state = plant_.state();
  t.contact = plant_.contact().in_contact;
  t.spring_length_m = plant_.contact().spring_length_m;
  t.spring_force_n = plant_.contact().spring_force_n;
  t.rotor_force_n = rotor_force_n_;
  t.energy_sum_newton_s = energy_.sum_ns();
  t.energy_norm_newton_s = energy_.norm_ns();
  t.energy_j = energy_.joules();
  t.touchdowns = plant_.touchdowns();
  t.hard_stops = plant_.hard_stops();
  t.crashed = plant_.crashed();
  t.on_stand = on_stand_;
  return t;
}

graph::EmulatorTruth truth_sample(const VehicleTruth& t) {
  graph::EmulatorTruth m;
  m.vehicle_id = t.vehicle_id;
  m.stamp_ns = t.stamp_ns;
  m.position_m = t.state.position_m;
  m.velocity_mps = t.state.velocity_mps;
  m.attitude = t.state.attitude;
  m.angular_velocity_radps = t.state.angular_velocity_radps;
  m.contact = t.contact;
  m.spring_length_m = t.spring_length_m;
  m.spring_force_n = t.spring_force_n;
  for (int i = 0; i < 4; ++i) m.rotor_force_n[static_cast<std::size_t>(i)] = t.rotor_force_n[i];
  m.energy_sum_newton_s = t.energy_sum_newton_s;
  m.energy_norm_newton_s = t.energy_norm_newton_s;
  m.energy_j = t.energy_j;
  m.touchdowns = static_cast<std::uint32_t>(t.touchdowns);
  m.hard_stops = static_cast<std::uint32_t>(t.hard_stops);
  m.on_stand = t.on_stand;
  return m;
}

}  // namespace pogo::emulator
