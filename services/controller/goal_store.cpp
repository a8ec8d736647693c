#include "goal_store.hpp"

#include "pogo/config/install_paths.hpp"
#include "pogo/graph/goal_modes.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace pogo::controller {
namespace {

using proto::Errc;
using proto::make_error;

constexpr std::string_view kStorePrefix = "controller-goals-";

// Doubles with 17 significant digits read back to the same bits.
std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

proto::Result<graph::GoalMode> mode_of(const std::string& name) {
  if (const auto m = graph::goal_mode_of(name)) return *m;
  return make_error(Errc::kBadValue, "unknown mode '" + name + "'");
}

}  // namespace

std::filesystem::path goal_store_path(const std::string& configured, const config::GraphIdentity& graph) {
  if (configured != "auto") return configured;
  return config::state_dir() / (std::string(kStorePrefix) + graph.key() + ".yaml");
}

std::vector<OtherStore> other_stores(const std::filesystem::path& own) {
  std::vector<OtherStore> out;
  std::error_code ec;
  const std::filesystem::path dir = own.has_parent_path() ? own.parent_path() : std::filesystem::path(".");
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kStorePrefix, 0) != 0 || entry.path().extension() != ".yaml" || entry.path() == own) continue;
    out.push_back({entry.path(), load_goals(entry.path())});
  }
  std::sort(out.begin(), out.end(), [](const OtherStore& a, const OtherStore& b) { return a.file < b.file; });
  return out;
}

proto::Status save_goals(const std::filesystem::path& file, const StoredGoals& stored) {
  std::ostringstream out;
  out << "# pogo-controller: the goals in force, for a restarted controller to resume (goal_store in controller.yaml)\n";
  out << "graph: {domain: " << stored.writer.domain << ", graph_id: " << quoted(stored.writer.graph_id)
      << ", netns: " << stored.writer.netns << "}\n";
  out << "written_ns: " << stored.written_ns << "\n";
  out << "goals:" << (stored.goals.empty() ? " []\n" : "\n");
  for (const auto& [id, g] : stored.goals) {
    out << "  - {vehicle_id: " << id << ", stamp_ns: " << g.stamp_ns << ", x_m: " << exact(g.position_m.x())
        << ", y_m: " << exact(g.position_m.y()) << ", z_m: " << exact(g.position_m.z()) << ", yaw_rad: " << exact(g.yaw_rad)
        << ", mode: " << graph::goal_mode_name(g.mode) << ", request_id: " << g.request_id
        << ", requester: " << quoted(g.requester) << "}\n";
  }
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) return make_error(Errc::kIo, file.parent_path().string() + ": " + ec.message());
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << out.str();
    f.flush();
    if (!f) return make_error(Errc::kIo, tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) return make_error(Errc::kIo, file.string() + ": " + ec.message());
  return proto::ok_status();
}

proto::Result<StoredGoals> load_goals(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return make_error(Errc::kIo, file.string() + ": no such file");
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    StoredGoals out;
    if (!root.IsMap() || !root["written_ns"] || !root["goals"] || !root["goals"].IsSequence()) {
      return make_error(Errc::kBadValue, file.string() + ": not a goal store (needs written_ns and goals)");
    }
    const YAML::Node writer = root["graph"];
    if (!writer || !writer.IsMap() || !writer["domain"] || !writer["graph_id"] || !writer["netns"]) {
      return make_error(Errc::kBadValue, file.string() + ": does not name the graph that wrote it (an older pogo-controller's)");
    }
    out.writer.domain = writer["domain"].as<int>();
    out.writer.graph_id = writer["graph_id"].as<std::string>();
    out.writer.netns = writer["netns"].as<std::uint64_t>();
    out.written_ns = root["written_ns"].as<graph::StampNs>();
    for (const auto& n : root["goals"]) {
      graph::Goal g;
      const int id = n["vehicle_id"].as<int>();
      if (id < 0 || id > 65535) return make_error(Errc::kBadValue, file.string() + ": vehicle_id " + std::to_string(id));
      g.vehicle_id = static_cast<graph::VehicleId>(id);
      g.stamp_ns = n["stamp_ns"].as<graph::StampNs>();
      g.position_m = {n["x_m"].as<double>(), n["y_m"].as<double>(), n["z_m"].as<double>()};
      g.yaw_rad = n["yaw_rad"].as<double>();
      const auto mode = mode_of(n["mode"].as<std::string>());
      if (!mode) return make_error(Errc::kBadValue, file.string() + ": " + mode.error().message);
      g.mode = *mode;
      g.request_id = n["request_id"].as<std::uint64_t>();
      g.requester = n["requester"].as<std::string>();
      g.origin = graph::GoalOrigin::kRestored;
      if (!g.position_m.allFinite() || !std::isfinite(g.yaw_rad)) {
        return make_error(Errc::kNonFinite, file.string() + ": goal of vehicle " + std::to_string(id) + " is not finite");
      }
      out.goals[g.vehicle_id] = g;
    }
    return out;
  } catch (const YAML::Exception& e) {
    return make_error(Errc::kBadValue, file.string() + ": " + e.what());
  }
}

}  // namespace pogo::controller
