// pogo_bench_latency: the pieces of the graph latency benchmark (bench_latency.sh runs them together).
//   hover      take off to a hover, wait until settled, then keep out of the way for the window and
//              write it (from_ns to_ns) to a file; fails if the vehicle is not hovering at the end
//   dds-writer the raw Fast DDS pair's writer: MocapPose samples on pogo/bench/one_hop at a rate
//   dds-reader its reader, in another process, woken by a WaitSet as the services are; logs each sample
//   wake-probe what this machine charges to wake an idle process: one process writes a stamp into a pipe
//              at a rate, another blocked in read() takes it (no DDS); the floor under every hop
//   report     the figures from the radio bridge's hop trace, the one-hop log and the window
//   one-hop    the raw pair's figures alone, from its log (raw_pair.sh: the pair with no graph beside it)
#include <CLI/CLI.hpp>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "latency_figures.hpp"
#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/security.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/requests/request_client.hpp"
#include "pogo/report/flight_summary.hpp"
#include "pogo/msg/convert.hpp"

namespace {

namespace dds = pogo::dds;
using pogo::bench::OneHopSample;

// The raw pair's own topic, with the stream profile and the pose's type: the payload of the first hop.
constexpr dds::Topic<pogo::msg::MocapPosePubSubType> kOneHopTopic{{"pogo/bench/one_hop", "pogo::msg::MocapPose", "stream"}};

dds::DdsConfig dds_config(int domain) {
  dds::DdsConfig c;
  c.domain_id = domain;
  c.identity = dds::resolve_tool_identity("tool-bench");
  return c;
}

/// Truth samples of one vehicle, while this object lives (a reader that is gone costs the graph nothing).
class TruthWatch {
 public:
  TruthWatch(dds::Participant& p, int vehicle)
      : vehicle_(vehicle), reader_(p, dds::kTruthTopic) {
    trigger_.attach(reader_.data_condition());
  }
  std::optional<pogo::msg::EmulatorTruth> next(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (trigger_.wait(0.2) == dds::Trigger::Wake::kShutdown) return std::nullopt;
      std::optional<pogo::msg::EmulatorTruth> last;
      for (auto& m : reader_.take_all()) {
        if (m.vehicle_id() == vehicle_) last = m;
      }
      if (last) return last;
    }
    return std::nullopt;
  }

 private:
  int vehicle_;
  dds::Reader<pogo::msg::EmulatorTruthPubSubType> reader_;
  dds::Trigger trigger_;
};

Eigen::Vector3d position(const pogo::msg::EmulatorTruth& t) { return {t.position_m().x(), t.position_m().y(), t.position_m().z()}; }
Eigen::Vector3d velocity(const pogo::msg::EmulatorTruth& t) { return {t.velocity_mps().x(), t.velocity_mps().y(), t.velocity_mps().z()}; }

struct HoverArgs {
  int domain = 0;
  int vehicle = 1;
  double z_m = 0.3;
  double window_s = 170.0;
  double settle_timeout_s = 60.0;
  std::string window_out;
};

int hover(const HoverArgs& a) {
  dds::Participant participant(dds_config(a.domain));
  const Eigen::Vector3d goal(0.0, 0.0, a.z_m);
  std::optional<TruthWatch> truth(std::in_place, participant, a.vehicle);
  if (!truth->next(30.0)) throw std::runtime_error("no ground truth from the emulator within 30 s");
  pogo::graph::Goal g;
  g.vehicle_id = static_cast<pogo::graph::VehicleId>(a.vehicle);
  g.stamp_ns = dds::graph_now_ns();
  g.position_m = goal;
  g.mode = pogo::graph::GoalMode::kHover;
  pogo::cli::GoalRequester goals(participant, "pogo_bench_latency");
  const auto sleep_s = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  if (const auto r = goals.ask_when_ready(g, 30.0, 30.0, sleep_s); r.kind != pogo::cli::RequestOutcome::Kind::kAccepted) {
    throw std::runtime_error(r.describe("hover goal"));
  }
  std::cerr << "hover: take-off to " << a.z_m << " m\n";
  pogo::report::SettleDetector settle;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.settle_timeout_s);
  while (true) {
    const auto t = truth->next(5.0);
    if (!t) throw std::runtime_error("ground truth stopped before the hover settled");
    if (settle.update(static_cast<double>(t->stamp_ns()) * 1e-9, position(*t), velocity(*t), goal)) break;
    if (std::chrono::steady_clock::now() > give_up) {
      const Eigen::Vector3d r = position(*t), v = velocity(*t);
      throw std::runtime_error("the hover did not settle in " + std::to_string(a.settle_timeout_s) + " s: at (" + std::to_string(r.x()) +
                               ", " + std::to_string(r.y()) + ", " + std::to_string(r.z()) + ") m, " + std::to_string(v.norm()) + " m/s");
    }
  }
  truth.reset();  // out of the graph for the measurement
  const std::int64_t from_ns = dds::graph_now_ns();
  std::cerr << "hover: settled; measuring for " << a.window_s << " s\n";
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.window_s);
  while (std::chrono::steady_clock::now() < end && !dds::Shutdown::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::int64_t to_ns = dds::graph_now_ns();
  if (dds::Shutdown::requested()) throw std::runtime_error("interrupted");
  truth.emplace(participant, a.vehicle);
  const auto t = truth->next(15.0);
  if (!t) throw std::runtime_error("no ground truth after the window");
  const double error_m = (position(*t) - goal).norm();
  std::ofstream(a.window_out) << from_ns << " " << to_ns << " " << error_m << "\n";
  std::cerr << "hover: done, " << 1000.0 * error_m << " mm from the goal\n";
  return error_m < pogo::report::kSettleRadiusM ? 0 : 1;
}

// Sleeps to an absolute CLOCK_MONOTONIC deadline one period after the last.
void sleep_one_period(timespec& next, std::int64_t period_ns) {
  next.tv_nsec += period_ns;
  while (next.tv_nsec >= 1'000'000'000) {
    next.tv_nsec -= 1'000'000'000;
    ++next.tv_sec;
  }
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
}

int dds_writer(int domain, double rate_hz) {
  dds::Participant participant(dds_config(domain));
  dds::Writer<pogo::msg::MocapPosePubSubType> writer(participant, kOneHopTopic);
  while (writer.matched() == 0 && !dds::Shutdown::requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  pogo::graph::MocapPose p;  // a pose like the bridge's: same type, so the same serialized size
  p.vehicle_id = 1;
  p.position_m = {0.01, -0.02, 0.3};
  p.tracking_valid = true;
  const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  std::uint32_t seq = 0;
  while (!dds::Shutdown::requested()) {
    sleep_one_period(next, period_ns);
    p.time.mocap_frame = ++seq;
    p.time.stamp_ns = p.time.mocap_stamp_ns = dds::graph_now_ns();
    writer.write(pogo::msg::to_msg(p));
  }
  return 0;
}

int dds_reader(int domain, const std::string& out) {
  dds::Participant participant(dds_config(domain));
  dds::Reader<pogo::msg::MocapPosePubSubType> reader(participant, kOneHopTopic);
  std::vector<OneHopSample> samples;
  samples.reserve(1 << 16);
  dds::Trigger trigger;
  trigger.attach(reader.data_condition());
  while (trigger.wait(1.0) != dds::Trigger::Wake::kShutdown) {
    const auto taken = reader.take_all();
    const auto now = dds::graph_now_ns();
    for (const auto& m : taken) samples.push_back({m.time().mocap_frame(), m.time().stamp_ns(), now});
  }
  std::ofstream f(out);
  f << pogo::bench::kOneHopHeader << "\n";
  for (const auto& s : samples) f << pogo::bench::to_csv_line(s) << "\n";
  return f ? 0 : 1;
}

int wake_probe(double rate_hz, int samples) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) throw std::runtime_error("wake-probe: pipe() failed");
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("wake-probe: fork() failed");
  if (child == 0) {
    close(pipe_fd[1]);
    std::vector<std::uint32_t> us;
    std::int64_t sent_ns = 0;
    while (read(pipe_fd[0], &sent_ns, sizeof sent_ns) == static_cast<ssize_t>(sizeof sent_ns)) {
      us.push_back(pogo::bench::to_us(sent_ns, dds::graph_now_ns()));
    }
    const auto l = pogo::report::summarize_latency(us);
    std::printf("process wake (pipe, %.0f Hz, %zu samples): p50 %5.0f us  p99 %5.0f us  max %6.0f us\n", rate_hz, l.samples, l.p50_us,
                l.p99_us, l.max_us);
    std::fflush(stdout);
    _exit(l.samples > 0 ? 0 : 1);
  }
  close(pipe_fd[0]);
  const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (int i = 0; i < samples && !dds::Shutdown::requested(); ++i) {
    sleep_one_period(next, period_ns);
    const std::int64_t now = dds::graph_now_ns();
    if (write(pipe_fd[1], &now, sizeof now) != static_cast<ssize_t>(sizeof now)) break;
  }
  close(pipe_fd[1]);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

struct ReportArgs {
  std::string trace, one_hop, window;
  double rate_hz = 60.0;
  double z_m = 0.3;
  std::size_t min_frames = 10000;
  std::string transport = "UDPv4 127.0.0.1";
  bool recorder = false;
};

int report(const ReportArgs& a) {
  const auto rows = pogo::service::read_hop_trace(a.trace);
  if (!rows) throw std::runtime_error(rows.error().message);
  const auto raw = pogo::bench::read_one_hop_log(a.one_hop);
  if (!raw) throw std::runtime_error(raw.error().message);
  std::ifstream w(a.window);
  std::int64_t from_ns = 0, to_ns = 0;
  double error_m = NAN;
  if (!(w >> from_ns >> to_ns >> error_m)) throw std::runtime_error(a.window + ": want FROM_NS TO_NS ERROR_M");
  const auto g = pogo::bench::graph_figures(*rows, from_ns, to_ns);
  const auto r = pogo::bench::one_hop_figures(*raw, from_ns, to_ns);
  const pogo::bench::BenchSetup setup{a.rate_hz, static_cast<double>(to_ns - from_ns) * 1e-9, a.z_m, error_m, a.transport, a.recorder};
  std::cout << pogo::bench::format_report(setup, g, r);
  if (g.frames.delivered < a.min_frames) {
    std::cerr << "pogo_bench_latency: only " << g.frames.delivered << " frames in the window, fewer than " << a.min_frames << "\n";
    return 1;
  }
  return 0;
}

// After the first second (discovery, first-sample mapping) to the end of the log.
int one_hop_only(const std::string& path) {
  const auto raw = pogo::bench::read_one_hop_log(path);
  if (!raw) throw std::runtime_error(raw.error().message);
  if (raw->empty()) throw std::runtime_error(path + ": no samples");
  const auto f = pogo::bench::one_hop_figures(*raw, raw->front().written_ns + 1'000'000'000, raw->back().written_ns);
  std::printf("raw Fast DDS, one hop, no graph: p50 %.0f us  p99 %.0f us  max %.0f us; %zu of %zu samples delivered\n", f.hop.p50_us,
              f.hop.p99_us, f.hop.max_us, f.samples.delivered, f.samples.expected);
  return f.samples.delivered > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  pogo::dds::Shutdown::install();
  CLI::App app{"The pieces of the graph latency benchmark (tests/benchmarks/latency/bench_latency.sh)", "pogo_bench_latency"};
  app.require_subcommand(1);
  int domain = 0;
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));

  HoverArgs h;
  auto* hover_cmd = app.add_subcommand("hover", "take off, settle, stay out of the graph for the window, check the hover");
  hover_cmd->add_option("--vehicle", h.vehicle)->capture_default_str();
  hover_cmd->add_option("--z", h.z_m, "hover height [m]")->check(CLI::Range(0.1, 2.0))->capture_default_str();
  hover_cmd->add_option("--window-s", h.window_s, "seconds measured after settling")->check(CLI::PositiveNumber)->capture_default_str();
  hover_cmd->add_option("--window-out", h.window_out, "file for FROM_NS TO_NS ERROR_M")->required();

  double rate_hz = 60.0;
  auto* writer_cmd = app.add_subcommand("dds-writer", "raw pair: write MocapPose samples until SIGINT");
  writer_cmd->add_option("--rate-hz", rate_hz)->check(CLI::Range(1.0, 10000.0))->capture_default_str();

  std::string reader_out;
  auto* reader_cmd = app.add_subcommand("dds-reader", "raw pair: take them in a WaitSet thread until SIGINT, then log");
  reader_cmd->add_option("--out", reader_out, "one-hop log (CSV)")->required();

  double probe_hz = 60.0;
  int probe_samples = 600;
  auto* probe_cmd = app.add_subcommand("wake-probe", "the cost of waking an idle process here (a pipe, no DDS)");
  probe_cmd->add_option("--rate-hz", probe_hz)->check(CLI::Range(1.0, 10000.0))->capture_default_str();
  probe_cmd->add_option("--samples", probe_samples)->check(CLI::Range(1, 1'000'000))->capture_default_str();

  std::string one_hop_log;
  auto* one_hop_cmd = app.add_subcommand("one-hop", "the raw pair's figures alone, from the dds-reader's log");
  one_hop_cmd->add_option("--one-hop", one_hop_log, "the dds-reader's log")->required();

  ReportArgs r;
  auto* report_cmd = app.add_subcommand("report", "print the figures");
  report_cmd->add_option("--trace", r.trace, "the radio bridge's --hop-trace file")->required();
  report_cmd->add_option("--one-hop", r.one_hop, "the dds-reader's log")->required();
  report_cmd->add_option("--window", r.window, "the hover's window file")->required();
  report_cmd->add_option("--rate-hz", r.rate_hz, "the mocap rate used")->capture_default_str();
  report_cmd->add_option("--z", r.z_m, "the hover height used")->capture_default_str();
  report_cmd->add_option("--min-frames", r.min_frames, "fail with fewer frames in the window")->capture_default_str();
  report_cmd->add_option("--transport", r.transport, "what carried the samples, for the report")->capture_default_str();
  report_cmd->add_flag("--recorder", r.recorder, "the recorder was in the graph, for the report");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    h.domain = domain;
    if (*hover_cmd) return hover(h);
    if (*writer_cmd) return dds_writer(domain, rate_hz);
    if (*reader_cmd) return dds_reader(domain, reader_out);
    if (*probe_cmd) return wake_probe(probe_hz, probe_samples);
    if (*one_hop_cmd) return one_hop_only(one_hop_log);
    return report(r);
  } catch (const std::exception& e) {
    std::cerr << "pogo_bench_latency: error: " << e.what() << "\n";
    return 1;
  }
}
