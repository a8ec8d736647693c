#include "pogo/service/service.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <spdlog/sinks/stdout_color_sinks.h>

#include "pogo/dds/cdr_codec.hpp"
#include "pogo/dds/graph.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/key_layouts.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/config/install_paths.hpp"
#include "pogo/service/log_forwarder.hpp"

namespace pogo::service {

std::string deploy_dir() { return config::deploy_dir().string(); }

namespace {

// The --help footer: the service's topics as the graph declares them, so the help cannot name topics it no longer uses.
std::string declared_topics(const std::string& service) {
  const dds::GraphParticipant* p = dds::find_participant(service);
  if (p == nullptr) return {};
  const auto list = [](std::span<const std::string_view> names) {
    std::string out;
    for (const std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out.empty() ? std::string("nothing") : out;
  };
  return "Topics (idl/graph.txt): " + (p->wakes.empty() ? std::string("its own loop") : "wakes on " + std::string(p->wakes)) +
         "; writes " + list(p->writes) + "; reads " + list(p->reads) + ".";
}

}  // namespace

void require_instances(std::size_t vehicles, std::int32_t max_instances, const std::string& what) {
  if (max_instances > 0 && vehicles > static_cast<std::size_t>(max_instances)) {
    throw std::invalid_argument(what + ": " + std::to_string(vehicles) + " vehicles, but the DDS profiles hold at most " +
                                std::to_string(max_instances) + " instances per endpoint (resourceLimitsQos in " +
                                dds::default_profiles_file() + ")");
  }
}

std::string instance_name(const std::string& option, const std::string& service) {
  if (!option.empty()) return option.substr(0, 64);
  const char* launched = std::getenv("POGO_PROCESS_NAME");
  return launched != nullptr && *launched != '\0' ? std::string(launched).substr(0, 64) : service;
}

StatusReporter::StatusReporter(dds::Participant& p, std::string service, std::string instance, std::int64_t started_ns, bool raw)
    : service_(std::move(service)), instance_(std::move(instance)), started_ns_(started_ns) {
  const std::string topic(dds::kStatusTopic.name);
  const std::string profile(dds::kStatusTopic.profile);
  if (!raw) {
    typed_ = std::make_unique<dds::Writer<msg::ServiceStatusPubSubType>>(p, dds::kStatusTopic);
    return;
  }
  const auto key = dds::key_layout_of(dds::kStatusTopic.type);
  if (!key) throw std::logic_error("no key layout for " + std::string(dds::kStatusTopic.type));
  raw_ = std::make_unique<dds::RawWriter>(p, topic, std::string(dds::kStatusTopic.type), *key, profile);
}

void StatusReporter::error(const std::string& what) {
  ++errors;
  last_error_ = what.substr(0, 255);
}

void StatusReporter::maybe_publish(std::int64_t now_ns) {
  if (last_ns_ != 0 && now_ns - last_ns_ < 1'000'000'000) return;
  msg::ServiceStatus s;
  s.instance(instance_);
  s.service(service_);
  s.stamp_ns(now_ns);
  s.started_ns(started_ns_);
  s.heartbeat(++heartbeat_);
  const double dt = last_ns_ == 0 ? 0.0 : static_cast<double>(now_ns - last_ns_) * 1e-9;
  s.trigger_rate_hz(dt > 0.0 ? static_cast<double>(samples_in - last_in_) / dt : 0.0);
  s.samples_in(samples_in);
  s.samples_out(samples_out);
  s.deadline_misses(deadline_misses);
  s.rejected(rejected);
  s.errors(errors);
  s.write_failures(write_failures);
  s.last_error(last_error_);
  if (typed_) {
    typed_->write(s);
  } else {
    raw_->write(dds::encode_cdr<msg::ServiceStatusPubSubType>(s));
  }
  last_ns_ = now_ns;
  last_in_ = samples_in;
}

int service_main(int argc, char** argv, const ServiceSpec& spec) {
  // Before anything this run can output, so every output of a restarted service is stamped after it.
  const std::int64_t started_ns = dds::graph_now_ns();
  dds::Shutdown::install();
  CLI::App app{spec.description, spec.name};
  app.footer(declared_topics(spec.name));
  std::string config_file = deploy_dir() + "/" + spec.default_config;
  std::vector<std::string> overrides;
  dds::DdsConfig dds_config;
  std::string level = "info";
  double clock_warn_s = 0.005;
  app.add_option("--config", config_file, "parameter file")->capture_default_str();
  app.add_option("--set", overrides, "override a parameter: KEY=VALUE (repeatable)");
  app.add_option("--domain", dds_config.domain_id, "DDS domain id (default: $POGO_DOMAIN, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--dds-profiles", dds_config.profiles_file, "Fast DDS XML profiles (default: deploy/dds/profiles.xml)");
  dds_config.identity = spec.name;
  dds_config.declared_as = spec.name;
  app.add_option("--secure", dds_config.security_dir, "DDS Security folder (pogo security init; default: $POGO_SECURE, else off)");
  CLI::Option* identity_option =
      app.add_option("--identity", dds_config.identity, "the identity of that folder to authenticate as")->capture_default_str();
  std::string instance;
  app.add_option("--instance", instance,
                 "this process's name in pogo/status, telling two of one service apart (default: $POGO_PROCESS_NAME, set by pogo "
                 "launch, else the service's name)");
  app.add_option("--log-level", level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.add_option("--clock-warn-s", clock_warn_s,
                 "another service's clock this far from this one's (s) is reported as an error (pogo/clock/offset)")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 60.0));
  if (spec.add_options) spec.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << spec.name << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }
  // Every line to stderr (pogo launch collects it) and, from info up, to pogo/log once the participant exists.
  LogForwarder forwarder(instance_name(instance, spec.name), spec.name);
  auto log = std::make_shared<spdlog::logger>(
      spec.name, spdlog::sinks_init_list{std::make_shared<spdlog::sinks::stderr_color_sink_mt>(), forwarder.sink()});
  spdlog::register_logger(log);
  log->set_level(spdlog::level::from_str(level));
  log->set_pattern("%H:%M:%S.%e %^%l%$ %v");
  try {
    config::ParamFile params = config::ParamFile::load(config_file);
    params.set_all(overrides);
    if (spec.declared_identity) {
      dds_config.declared_as = spec.declared_identity(params);
      if (identity_option->count() == 0) dds_config.identity = dds_config.declared_as;
    }
    dds_config.domain_id = dds::resolve_domain(dds_config.domain_id);
    dds::Participant participant(dds_config);
    const std::string instance_id = instance_name(instance, spec.name);
    StatusReporter status(participant, spec.name, instance_id, started_ns, spec.raw_endpoints);
    forwarder.open(participant, spec.raw_endpoints);
    // The recorder's participant reads every topic raw, which typed endpoints of the clock topics would clash with.
    const auto clock = spec.raw_endpoints ? ClockSync::disabled()
                                          : std::make_unique<ClockSync>(participant, spec.name, log,
                                                                        static_cast<std::int64_t>(clock_warn_s * 1e9));
    ServiceContext ctx{spec.name, params, participant, log, status, *clock, dds_config.domain_id, instance_id, &forwarder};
    log->info("started (config {}, domain {})", config_file, dds_config.domain_id);
    const int code = spec.run(ctx);
    log->info("stopped");
    return code;
  } catch (const config::ParamError& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}

}  // namespace pogo::service
