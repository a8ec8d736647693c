// pogo-recorder: every project topic (or those the include/exclude patterns take) to MCAP files,
// through type-agnostic raw subscriptions: the types are known only by their embedded IDL schemas.
// Trigger: data on any recorded topic (one WaitSet over all of them); the watchdog closes chunks that
// have been open for chunk_duration_s, so a SIGKILLed recorder loses at most that much.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/raw_reader.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/recorder/params.hpp"
#include "pogo/recorder/recording.hpp"
#include "pogo/schemas/schemas.hpp"
#include "pogo/service/cpu_time.hpp"
#include "pogo/service/service.hpp"
#include "pogo/service/wake_loop.hpp"
#include "raw_taps.hpp"
#include "run_files.hpp"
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

int run(pogo::service::ServiceContext& ctx) {
  pogo::config::Section root = ctx.params.root();
  const auto params = pogo::recorder::load_recording_params(root.section("recorder"));
  const auto view = pogo::view::load_view_params(root.section("view"));
  root.finish();
  const std::string name = options.name.empty() ? pogo::recorder::default_name() : options.name;
  fs::create_directories(options.out_dir);
  Recording recording(
      params, pogo::recorder::unused_base(options.out_dir, name, params.splits()),
      [](std::string_view type) -> std::optional<std::string_view> {
        if (const auto* s = pogo::schemas::find(type)) return s->idl_text;
        for (const auto& v : pogo::view::view_channels()) {
          if (v.channel.schema->name == type) return v.channel.schema->idl_text;
        }
        return std::nullopt;
      },
      pogo::recorder::run_metadata(ctx.params, params, name, dds::graph_now_ns()), "pogodrone " POGO_VERSION " pogo-recorder");

  dds::Trigger trigger;
  pogo::recorder::RawTaps taps(ctx.participant, recording, trigger, view);
  ctx.log->info("recording {} topics to {}", taps.size(), recording.files().back().string());

  const double cpu0 = pogo::service::process_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  std::size_t files_seen = 1;
  const bool ok = pogo::service::run_wakes(ctx, trigger, {[] { return kWatchdogS; }, [&](const pogo::service::Wake& w) {
    if (!taps.drain(recording, ctx)) return false;
    if (const auto s = recording.tick(w.now_ns); !s) {
      ctx.log->error("{}", s.error().message);
      return false;
    }
    if (recording.files().size() != files_seen) {
      files_seen = recording.files().size();
      ctx.log->info("split: now recording to {}", recording.files().back().string());
    }
    return true;
  }});
  const bool drained = ok && taps.drain(recording, ctx);
  const auto closed = recording.close();
  if (!closed) ctx.log->error("{}", closed.error().message);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = pogo::service::process_cpu_seconds() - cpu0;
  ctx.log->info("recorded {} messages in {} file(s), last {}; CPU {:.2f} s over {:.1f} s ({:.1f} % of one core)",
                recording.messages(), recording.files().size(), recording.files().back().string(), cpu_s, wall_s,
                wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0);
  for (const auto& [topic, count] : recording.topics()) {
    ctx.log->info("  {}: {} messages ({})", topic, count.messages, count.type_name);
  }
  return drained && closed ? 0 : 1;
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
