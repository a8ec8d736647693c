// `pogo report` as a user meets it: the real binary on an MCAP file written here from the synthetic
// flight (whose answers are known), a cut copy of it, and misuse.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/mcap/writer.hpp"
#include "pogo/msg/convert.hpp"
#include "pogo/test_support/child_process.hpp"
#include "pogo/test_support/temp_dir.hpp"
#include "synthetic_flight.hpp"

namespace pogo::report {
namespace {

namespace fs = std::filesystem;

using pogo::test_support::read_text;
using pogo::test_support::TempDir;
using CliRun = pogo::test_support::Finished;

CliRun pogo(const std::vector<std::string>& args, const TempDir& d) {
  return pogo::test_support::run_to_end(POGO_BIN, args, d, 120.0);
}

/// The synthetic flight as a recorder would write it: one channel per topic, log time 1 ms after the stamp.
/// Returns the number of messages.
std::size_t write_recording(const fs::path& path, const Recording& rec) {
  auto w = mcap::Writer::open(path.string(), {});
  if (!w) throw std::runtime_error(w.error().message);
  std::map<std::string, std::uint16_t> channel;
  for (const auto& t : pogo::dds::kAllTopics) {
    const auto schema = w->add_schema(std::string(t.type), "omgidl", "// schema text is not read by the report");
    const auto ch = w->add_channel(*schema, std::string(t.name), "cdr");
    channel[std::string(t.name)] = *ch;
  }
  std::size_t n = 0;
  const auto put = [&](std::string_view topic, StampNs stamp, const std::vector<std::uint8_t>& cdr) {
    if (cdr.empty()) throw std::runtime_error("encode failed");
    const auto s = w->write(channel.at(std::string(topic)), static_cast<std::uint32_t>(n), static_cast<std::uint64_t>(stamp + 1'000'000),
                            static_cast<std::uint64_t>(stamp), cdr);
    if (!s) throw std::runtime_error(s.error().message);
    ++n;
  };
  namespace d = pogo::dds;
  for (const auto& g : rec.goals) put(d::kGoalTopic.name, g.stamp_ns, d::encode_cdr<msg::GoalPubSubType>(msg::to_msg(g)));
  for (std::size_t i = 0; i < rec.commands.size(); ++i) {
    const StampNs t = rec.commands[i].time.stamp_ns;
    put(d::kPoseTopic.name, t, d::encode_cdr<msg::MocapPosePubSubType>(msg::to_msg(rec.poses[i])));
    put(d::kTruthTopic.name, t, d::encode_cdr<msg::EmulatorTruthPubSubType>(msg::to_msg(rec.truth[i])));
    put(d::kCommandTopic.name, t, d::encode_cdr<msg::ControlCommandPubSubType>(msg::to_msg(rec.commands[i])));
  }
  for (const auto& r : rec.radio) put(d::kRadioStatusTopic.name, r.stamp_ns, d::encode_cdr<msg::RadioLinkStatusPubSubType>(msg::to_msg(r)));
  // One undecodable sample: counted as rejected, never a crash.
  put(d::kCommandTopic.name, rec.commands.back().time.stamp_ns, {0x00, 0x01, 0x00, 0x00, 0x07});
  const auto closed = w->close();
  if (!closed) throw std::runtime_error(closed.error().message);
  return n;
}

bool is_png(const fs::path& p) { return read_text(p).rfind("\x89PNG", 0) == 0; }

TEST(ReportCli, WritesTheFiguresAndTheSummaryOfAKnownFlight) {
  TempDir d;
  const fs::path file = d.path / "flight.mcap";
  write_recording(file, test::synthetic_flight());
  const CliRun r = pogo({"report", file.string(), "--out", (d.path / "rep").string()}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("vehicle 1: PogoDrone emulated flight: 2 bounces from 0.30 m in 6.0 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 figures"), std::string::npos) << r.out;
  const fs::path rep = d.path / "rep";
  for (const char* png : {"v1_position.png", "v1_phases.png", "v1_thrust.png", "v1_energy.png", "v1_latency.png"}) {
    EXPECT_TRUE(is_png(rep / png)) << png;
    EXPECT_TRUE(fs::exists(rep / fs::path(png).replace_extension(".gp"))) << png;
  }
  for (const char* csv : {"v1_track.csv", "v1_commands.csv", "v1_truth.csv", "v1_energy.csv", "v1_latency.csv"}) {
    EXPECT_GT(fs::file_size(rep / csv), 20u) << csv;
  }
  const std::string track = read_text(rep / "v1_track.csv");
  EXPECT_EQ(std::count(track.begin(), track.end(), '\n'), 2201);
  const std::string md = read_text(rep / "summary.md");
  for (const char* want :
       {"# Flight report: ", "bounce 12.000 N s, hover for the same time 18.000 N s: saving 33.3 %",
        "bounce 6.000 N s, hover for the same time 9.000 N s: saving 33.3 %", "hover position RMS error: 5.0 mm over 7 s",
        "1000 commands: p50 501 us, p99 991 us, max 1000 us", "fly 2050, safe level 50, stop 100, emergency stop 0",
        "4 frames missing", "| pogo/emulator/truth | pogo::msg::EmulatorTruth | 2200 | 0 | 100.0 |",
        "| pogo/command | pogo::msg::ControlCommand | 2201 | 1 |", "| pogo/status | pogo::msg::ServiceStatus | 0 | 0 |",
        "3 drops, 2 bounces", "![", "v1_energy.png)"}) {
    EXPECT_NE(md.find(want), std::string::npos) << "missing: " << want << "\n" << md;
  }
  EXPECT_EQ(md.find("Damaged"), std::string::npos);
  // The figures are reproducible from the files beside them.
  fs::remove(rep / "v1_energy.png");
  ASSERT_EQ(std::system(("cd " + rep.string() + " && gnuplot v1_energy.gp").c_str()), 0);
  EXPECT_TRUE(is_png(rep / "v1_energy.png"));
}

TEST(ReportCli, ACutRecordingReportsItsReadablePart) {
  TempDir d;
  const fs::path full = d.path / "full.mcap";
  write_recording(full, test::synthetic_flight());
  const std::string bytes = read_text(full);
  const fs::path cut = d.path / "cut.mcap";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const CliRun r = pogo({"report", cut.string(), "--out", (d.path / "rep").string()}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("damaged recording"), std::string::npos) << r.err;
  const std::string md = read_text(d.path / "rep" / "summary.md");
  EXPECT_NE(md.find("**Damaged recording**: truncated"), std::string::npos) << md;
  EXPECT_NE(md.find("readable part only"), std::string::npos) << md;
  // About half the flight is there: the hover, not the end of the bouncing.
  EXPECT_NE(md.find("| hover | 0.00 | 10.00 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| pogo/emulator/truth | pogo::msg::EmulatorTruth | 2200 |"), std::string::npos) << md;
  EXPECT_TRUE(is_png(d.path / "rep" / "v1_position.png"));
}

TEST(ReportCli, MisuseAndNonMcapGiveOneLineErrors) {
  TempDir d;
  std::ofstream(d.path / "not.mcap") << "hello, not a recording\n";
  CliRun r = pogo({"report", (d.path / "not.mcap").string(), "--out", (d.path / "rep").string()}, d);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("pogo: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = pogo({"report", (d.path / "not.mcap").string()}, d);  // no --out
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("pogo: error: ", 0), 0u) << r.err;
  r = pogo({"report", (d.path / "missing.mcap").string(), "--out", (d.path / "rep").string()}, d);
  EXPECT_EQ(r.code, 2);
}

}  // namespace
}  // namespace pogo::report
