#pragma once
// One filled sample of every topic type (every field away from its default), their serialized CDR as
// the typed writers make it, and the self-contained IDL of each type, for the raw endpoint tests.

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "pogo/msg/CommandReplyPubSubTypes.h"
#include "pogo/msg/ControlCommandPubSubTypes.h"
#include "pogo/msg/EmulatorControlPubSubTypes.h"
#include "pogo/msg/EmulatorTruthPubSubTypes.h"
#include "pogo/msg/GoalPubSubTypes.h"
#include "pogo/msg/MocapPosePubSubTypes.h"
#include "pogo/msg/RadioLinkStatusPubSubTypes.h"
#include "pogo/msg/ServiceStatusPubSubTypes.h"
#include "pogo/msg/VehicleStatePubSubTypes.h"

namespace pogo::dds::test {

inline msg::Vector3 vec(double x, double y, double z) {
  msg::Vector3 v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

inline msg::Quaternion quat(double x, double y, double z, double w) {
  msg::Quaternion q;
  q.x(x);
  q.y(y);
  q.z(z);
  q.w(w);
  return q;
}

inline msg::Provenance provenance(long long stamp_ns) {
  msg::Provenance p;
  p.stamp_ns(stamp_ns);
  p.mocap_stamp_ns(stamp_ns - 1200);
  p.mocap_frame(4242);
  p.trigger_stamp_ns(stamp_ns - 300);
  return p;
}

inline msg::MocapPose mocap_pose(unsigned short id) {
  msg::MocapPose m;
  m.vehicle_id(id);
  m.time(provenance(1'700'000'000'123'456'789));
  m.position_m(vec(1.5, -2.25, 0.3));
  m.attitude(quat(0.1, -0.2, 0.3, 0.927));
  m.mean_error_m(0.00042);
  m.tracking_valid(true);
  return m;
}

inline msg::VehicleState vehicle_state(unsigned short id) {
  msg::VehicleState m;
  m.vehicle_id(id);
  m.time(provenance(1'700'000'000'223'456'789));
  m.position_m(vec(0.1, 0.2, 0.31));
  m.velocity_mps(vec(-0.5, 0.25, 1.75));
  m.attitude(quat(0.0, 0.0, 0.7071, 0.7071));
  m.angular_velocity_radps(vec(3.0, -4.0, 5.0));
  m.validity(msg::STATE_PREDICTING);
  return m;
}

inline msg::ControlCommand control_command(unsigned short id) {
  msg::ControlCommand m;
  m.vehicle_id(id);
  m.time(provenance(1'700'000'000'323'456'789));
  m.kind(msg::COMMAND_SAFE_LEVEL);
  m.thrust_n(0.287);
  m.roll_rad(0.01);
  m.pitch_rad(-0.02);
  m.yaw_rad(1.57);
  m.yaw_rate_radps(-0.3);
  m.phase(msg::PHASE_REBOUND);
  m.goal_stamp_ns(1'699'999'999'000'000'000);
  return m;
}

inline msg::Goal goal(unsigned short id, double z_m = 0.3) {
  msg::Goal m;
  m.vehicle_id(id);
  m.stamp_ns(1'700'000'000'423'456'789);
  m.position_m(vec(-1.0, 2.0, z_m));
  m.yaw_rad(0.5);
  m.mode(msg::GOAL_BOUNCE);
  m.request_id(0xfedcba9876543210ULL);
  m.requester("pogo goal (pid 4242 on lab-pc)");
  m.origin(msg::GOAL_RESTORED);
  return m;
}

inline msg::RadioLinkStatus radio_link_status(unsigned short id) {
  msg::RadioLinkStatus m;
  m.vehicle_id(id);
  m.stamp_ns(1'700'000'000'523'456'789);
  m.uri("radio://0/80/2M/E7E7E7E7E7");
  m.sent(1000);
  m.acked(990);
  m.retries(17);
  m.lost(3);
  m.received(880);
  m.link_lost(true);
  m.command_age_s(0.0123);
  m.stop_setpoints(5);
  m.latency_us({600, 700, 1322, 3359});
  return m;
}

inline msg::EmulatorTruth emulator_truth(unsigned short id) {
  msg::EmulatorTruth m;
  m.vehicle_id(id);
  m.stamp_ns(1'700'000'000'623'456'789);
  m.position_m(vec(0.01, 0.02, 0.8));
  m.velocity_mps(vec(0.1, -0.1, -2.0));
  m.attitude(quat(0.01, 0.02, 0.03, 0.9993));
  m.angular_velocity_radps(vec(0.5, 0.6, 0.7));
  m.contact(true);
  m.spring_length_m(0.085);
  m.spring_force_n(12.5);
  m.rotor_force_n({0.07, 0.08, 0.09, 0.1});
  m.energy_sum_newton_s(8.097);
  m.energy_norm_newton_s(5.73);
  m.energy_j(71.4);
  m.touchdowns(2);
  m.hard_stops(1);
  return m;
}

inline msg::EmulatorControl emulator_control(unsigned short id) {
  msg::EmulatorControl m;
  m.vehicle_id(id);
  m.stamp_ns(1'700'000'000'723'456'789);
  m.action(msg::EMULATOR_PUSH);
  m.delta_v_mps({0.1, 0.2, -0.3});
  m.delta_w_radps({1.0, -2.0, 3.0});
  m.request_id(0x0123456789abcdefULL);
  m.requester("pogo emulator (pid 7)");
  return m;
}

inline msg::ServiceStatus service_status(const std::string& instance) {
  msg::ServiceStatus m;
  m.instance(instance);
  m.service("pogo-estimator");
  m.stamp_ns(1'700'000'000'823'456'789);
  m.started_ns(1'699'999'923'000'000'001);
  m.heartbeat(77);
  m.trigger_rate_hz(59.94);
  m.samples_in(123456);
  m.samples_out(123400);
  m.deadline_misses(2);
  m.rejected(1);
  m.errors(0);
  m.write_failures(9);
  m.last_error("none yet");
  return m;
}

inline msg::CommandReply command_reply(unsigned long long request_id) {
  msg::CommandReply m;
  m.request_id(request_id);
  m.stamp_ns(1'700'000'000'923'456'789);
  m.service("pogo-controller");
  m.vehicle_id(11);
  m.outcome(msg::REPLY_REFUSED);
  m.reason("vehicle 11 is not configured (vehicles.ids: [1])");
  return m;
}

/// The bytes a typed writer publishes (encapsulation header first).
template <class PubSub>
std::vector<std::uint8_t> serialized(const typename PubSub::type& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(const_cast<typename PubSub::type*>(&sample), &payload)) return {};
  return {payload.data, payload.data + payload.length};
}

/// The same sample in big-endian CDR (what a big-endian host's writer sends).
template <class Sample>
std::vector<std::uint8_t> serialized_big_endian(const Sample& sample) {
  std::vector<char> buffer(64 * 1024);
  eprosima::fastcdr::FastBuffer fast(buffer.data(), buffer.size());
  eprosima::fastcdr::Cdr ser(fast, eprosima::fastcdr::Cdr::BIG_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  ser.serialize_encapsulation();
  sample.serialize(ser);
  return {buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(ser.getSerializedDataLength())};
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// idl/<name>.idl with Common.idl in front, as a self-contained schema text (the include line stays:
/// a preprocessor line the key parser skips).
inline std::string self_contained_idl(const std::string& idl_dir, const std::string& name) {
  return read_text(idl_dir + "/Common.idl") + "\n" + read_text(idl_dir + "/" + name + ".idl");
}

}  // namespace pogo::dds::test
