#include "pogo/vrpn/tracker_client.hpp"

#include <algorithm>
#include <variant>

namespace pogo::vrpn {

using proto::make_error;

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

Result<TrackerClient> TrackerClient::connect(const ClientConfig& config, TimeVal now) {
  if (config.bindings.empty()) return make_error(Errc::kBadValue, "vrpn client: no tracker bindings");
  std::vector<std::string> trackers;
  std::map<Route, std::uint32_t> routes;
  for (const auto& b : config.bindings) {
    const std::string_view name = service_name(b.tracker);
    if (auto s = validate_name(name); !s) {
      return make_error(s.error().code, "vrpn client: tracker '" + b.tracker + "': " + s.error().message);
    }
    auto it = std::find(trackers.begin(), trackers.end(), name);
    if (it == trackers.end()) it = trackers.insert(trackers.end(), std::string(name));
    const Route route{static_cast<std::size_t>(it - trackers.begin()), b.sensor};
    if (!routes.emplace(route, b.vehicle_id).second) {
      return make_error(Errc::kBadValue, "vrpn client: tracker '" + std::string(name) + "' sensor " +
                                             std::to_string(b.sensor) + " bound twice");
    }
  }

  auto stream = proto::TcpStream::connect(config.server, config.connect_timeout_ms);
  if (!stream) return stream.error();
  auto connection = Connection::handshake(std::move(stream).value(), config.connect_timeout_ms);
  if (!connection) return connection.error();

  // Describe ourselves the way a vrpn_Connection with one vrpn_Tracker_Remote per tracker would:
  // the control sender and connection types first, so the ids match what VRPN would assign.
  Connection& c = *connection;
  if (auto s = c.describe_sender(0, kControlSender, now); !s) return s.error();
  for (std::size_t i = 0; i < trackers.size(); ++i) {
    if (auto s = c.describe_sender(static_cast<std::int32_t>(i + 1), trackers[i], now); !s) return s.error();
  }
  std::int32_t type_id = 0;
  for (const auto name : kConnectionTypes) {
    if (auto s = c.describe_type(type_id++, name, now); !s) return s.error();
  }
  if (auto s = c.describe_type(type_id, kPosQuatType, now); !s) return s.error();

  return TrackerClient(std::move(connection).value(), std::move(trackers), std::move(routes));
}

Result<std::vector<Pose>> TrackerClient::poll(int timeout_ms) {
  auto messages = connection_.receive(timeout_ms);
  if (!messages) return messages.error();
  std::vector<Pose> poses;
  for (const Message& m : *messages) {
    ++stats_.messages;
    if (m.type < 0) {
      if (auto s = handle_system(m); !s) {
        // The ids are now unreliable; hand back what was good and fail from the next poll on.
        connection_.abort(s.error());
        if (poses.empty()) return s.error();
        return poses;
      }
    } else if (m.type == remote_pos_quat_type_) {
      handle_pos_quat(m, poses);
    } else {
      ++stats_.other;
    }
  }
  return poses;
}

Status TrackerClient::handle_system(const Message& m) {
  auto decoded = decode_system_message(m.view());
  if (!decoded) {
    // VRPN ignores system types it has no handler for; so do we.
    if (decoded.error().code == Errc::kUnknownType) {
      ++stats_.other;
      return proto::ok_status();
    }
    return decoded.error();
  }
  std::visit(Overloaded{
                 [&](const SenderDescription& d) {
                   // A description may reuse an id, so forget what it meant before.
                   remote_trackers_.erase(d.id);
                   const auto it = std::find(trackers_.begin(), trackers_.end(), d.name);
                   if (it != trackers_.end()) {
                     remote_trackers_[d.id] = static_cast<std::size_t>(it - trackers_.begin());
                   }
                 },
                 [&](const TypeDescription& d) {
                   if (d.name == kPosQuatType) {
                     remote_pos_quat_type_ = d.id;
                   } else if (d.id == remote_pos_quat_type_) {
                     remote_pos_quat_type_ = -1;
                   }
                 },
                 [&](const Disconnect&) {
                   remote_trackers_.clear();
                   remote_pos_quat_type_ = -1;
                 },
                 // Servers never ask a TCP-only client for UDP, and we do not log for anyone.
                 [&](const UdpDescription&) { ++stats_.other; },
                 [&](const LogDescription&) { ++stats_.other; },
             },
             *decoded);
  return proto::ok_status();
}

void TrackerClient::handle_pos_quat(const Message& m, std::vector<Pose>& out) {
  const auto report = decode_pos_quat(m.body);
  if (!report) {
    ++stats_.bad_pos_quat;
    return;
  }
  const auto tracker = remote_trackers_.find(m.sender);
  if (tracker == remote_trackers_.end()) {
    ++stats_.unknown_sender;
    return;
  }
  const auto route = routes_.find({tracker->second, report->sensor});
  if (route == routes_.end()) {
    ++stats_.unknown_sensor;
    return;
  }
  ++stats_.poses;
  out.push_back(Pose{route->second, report->position_m, report->quat_xyzw, m.time});
}

bool TrackerClient::tracker_announced(std::string_view tracker) const {
  if (remote_pos_quat_type_ < 0) return false;
  const std::string_view name = service_name(tracker);
  return std::any_of(remote_trackers_.begin(), remote_trackers_.end(),
                     [&](const auto& entry) { return trackers_[entry.second] == name; });
}

}  // namespace pogo::vrpn
