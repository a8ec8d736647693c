// pogo-recorder: every project topic (or those the include/exclude patterns take) to MCAP files,
// through type-agnostic raw subscriptions: the types are known only by their embedded IDL schemas.
// Trigger: data on any recorded topic (one WaitSet over all of them); the watchdog closes chunks that
// have been open for chunk_duration_s, so a SIGKILLed recorder loses at most that much.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/raw_reader.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/recorder/params.hpp"
#include "pogo/recorder/recording.hpp"
#include "pogo/schemas/schemas.hpp"
#include "pogo/service/service.hpp"
#include "pogo/graph/service_names.hpp"

namespace {

namespace dds = pogo::dds;
namespace fs = std::filesystem;
using pogo::recorder::Recording;

constexpr double kWatchdogS = 0.1;

struct Options {
  std::string out_dir = "runs";
  std::string name;  // file base name; empty: $POGO_RUN_NAME, else the local start time
};
Options options;

std::string default_name() {
  if (const char* env = std::getenv("POGO_RUN_NAME"); env != nullptr && *env != '\0') return env;
  const std::time_t t = std::time(nullptr);
  std::tm local{};
  localtime_r(&t, &local);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &local);
  return buf;
}

// A restarted recorder (or two runs in one second) must never overwrite a recording: -2, -3, ...
fs::path unused_base(const fs::path& dir, const std::string& name, bool splits) {
  for (int n = 1;; ++n) {
    const std::string candidate = n == 1 ? name : name + "-" + std::to_string(n);
    const fs::path first = dir / (candidate + (splits ? "_0.mcap" : ".mcap"));
    if (!fs::exists(first)) return dir / candidate;
  }
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw pogo::config::ParamError("metadata_files: cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// What makes a run reproducible later: the software, the recorder's own parameters, and the
// configuration files of the services (pogo replay loads the estimator's and controller's from here).
std::vector<pogo::mcap::Metadata> run_metadata(const pogo::config::ParamFile& params,
                                               const pogo::recorder::RecordingParams& p, const std::string& name) {
  std::ostringstream config;
  config << params.node();
  std::vector<pogo::mcap::Metadata> out{{"pogo.run",
                                         {{"software", "pogodrone " POGO_VERSION},
                                          {"run_name", name},
                                          {"started_ns", std::to_string(dds::graph_now_ns())},
                                          {"recorder_config", config.str()}}}};
  const fs::path config_dir = fs::path(params.name()).parent_path();
  for (const auto& f : p.metadata_files) {
    const fs::path path = fs::path(f).is_absolute() ? fs::path(f) : config_dir / f;
    out.push_back({"pogo.config", {{"file", path.filename().string()}, {"path", fs::weakly_canonical(path).string()},
                                   {"text", read_text(path)}}});
  }
  return out;
}

struct Subscription {
  std::string topic;
  std::string type;  ///< the IDL type, for the channel
  std::unique_ptr<dds::RawReader> reader;
};

struct Pending {
  const Subscription* from;
  dds::RawSample sample;
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

int run(pogo::service::ServiceContext& ctx) {
  pogo::config::Section root = ctx.params.root();
  const auto params = pogo::recorder::load_recording_params(root.section("recorder"));
  root.finish();
  const std::string name = options.name.empty() ? default_name() : options.name;
  fs::create_directories(options.out_dir);
  Recording recording(
      params, unused_base(options.out_dir, name, params.splits()),
      [](std::string_view type) -> std::optional<std::string_view> {
        if (const auto* s = pogo::schemas::find(type)) return s->idl_text;
        return std::nullopt;
      },
      run_metadata(ctx.params, params, name), "pogodrone " POGO_VERSION " pogo-recorder");

  std::vector<Subscription> subs;
  dds::Trigger trigger;
  for (const auto& t : dds::kAllTopics) {
    if (!recording.wants(t.name)) continue;
    const auto* schema = pogo::schemas::find(t.type);
    // The record_* profiles keep a deep history: a burst between two wakes must not overwrite samples.
    auto reader = std::make_unique<dds::RawReader>(ctx.participant, std::string(t.name), std::string(t.type),
                                                   schema != nullptr && schema->keyed, pogo::dds::deep_history_profile(t.profile));
    trigger.attach(reader->data_condition());
    subs.push_back({std::string(t.name), std::string(t.type), std::move(reader)});
  }
  ctx.log->info("recording {} topics to {}", subs.size(), recording.files().back().string());

  const double cpu0 = cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  std::vector<Pending> batch;
  const auto drain = [&]() -> bool {
    batch.clear();
    for (auto& s : subs) {
      for (auto& sample : s.reader->take_all()) batch.push_back({&s, std::move(sample)});
    }
    // One wake can hold samples of several topics: in the file they go in the order they arrived.
    std::stable_sort(batch.begin(), batch.end(), [](const Pending& a, const Pending& b) {
      return a.sample.reception_stamp_ns < b.sample.reception_stamp_ns;
    });
    for (const auto& p : batch) {
      ++ctx.status.samples_in;
      const auto s = recording.record(p.from->topic, p.from->type, p.sample.cdr, p.sample.source_stamp_ns,
                                      p.sample.reception_stamp_ns);
      if (!s) {
        ctx.log->error("{}", s.error().message);
        ctx.status.error(s.error().message);
        return false;
      }
      ++ctx.status.samples_out;
    }
    return true;
  };

  bool ok = true;
  std::size_t files_seen = 1;
  while (ok && trigger.wait(kWatchdogS) != dds::Trigger::Wake::kShutdown) {
    ok = drain();
    const auto now = dds::graph_now_ns();
    if (ok) {
      if (const auto s = recording.tick(now); !s) {
        ctx.log->error("{}", s.error().message);
        ok = false;
      }
    }
    if (recording.files().size() != files_seen) {
      files_seen = recording.files().size();
      ctx.log->info("split: now recording to {}", recording.files().back().string());
    }
    ctx.status.maybe_publish(now);
  }
  if (ok) ok = drain();
  const auto closed = recording.close();
  if (!closed) ctx.log->error("{}", closed.error().message);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = cpu_seconds() - cpu0;
  ctx.log->info("recorded {} messages in {} file(s), last {}; CPU {:.2f} s over {:.1f} s ({:.1f} % of one core)",
                recording.messages(), recording.files().size(), recording.files().back().string(), cpu_s, wall_s,
                wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0);
  for (const auto& [topic, count] : recording.topics()) {
    ctx.log->info("  {}: {} messages ({})", topic, count.messages, count.type_name);
  }
  return ok && closed ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return pogo::service::service_main(
      argc, argv,
      {std::string(pogo::graph::kRecorderService), "every topic to MCAP files (Foxglove, Lichtblick, pogo info/play/replay/report)", "recorder.yaml",
       [](CLI::App& app) {
         app.add_option("--out", options.out_dir, "folder of the recordings")->capture_default_str();
         app.add_option("--name", options.name, "file base name (default: $POGO_RUN_NAME, else the start time)");
       },
       run, /*raw_endpoints=*/true});
}
