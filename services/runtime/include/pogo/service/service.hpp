#pragma once
// What every service main shares: the command line (--config FILE, --set KEY=VALUE, --domain N,
// --dds-profiles FILE, --log-level L, --clock-warn-s S, --instance NAME), the YAML parameters with overrides, one DDS participant from the
// profiles, spdlog logging prefixed with the service name, SIGINT/SIGTERM shutdown, and the
// once-a-second ServiceStatus heartbeat on pogo/status.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <spdlog/spdlog.h>
#include <string>

#include "pogo/config/param_file.hpp"
#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/raw_writer.hpp"
#include "pogo/msg/ServiceStatusPubSubTypes.h"
#include "pogo/service/clock_sync.hpp"

namespace pogo::service {

class LogForwarder;

class StatusReporter {
 public:
  /// raw: publish through a raw writer, for a process whose participant reads pogo/status raw (the
  /// recorder): a participant cannot hold typed and raw endpoints of one type. started_ns: when this
  /// run of the service began (graph clock), which every status carries so a replay can tell runs apart.
  /// instance: which process of the service this is (the status's key; see ServiceStatus.idl).
  StatusReporter(dds::Participant& p, std::string service, std::string instance, std::int64_t started_ns, bool raw = false);

  std::uint64_t samples_in = 0;
  std::uint64_t samples_out = 0;
  std::uint64_t rejected = 0;
  std::uint64_t errors = 0;
  std::uint64_t deadline_misses = 0;
  std::uint64_t write_failures = 0;  ///< samples the middleware refused (the service adds up its writers')

  void error(const std::string& what);
  /// Publishes when a second has passed since the last status (now_ns: the graph clock).
  void maybe_publish(std::int64_t now_ns);

 private:
  std::unique_ptr<dds::Writer<msg::ServiceStatusPubSubType>> typed_;
  std::unique_ptr<dds::RawWriter> raw_;
  std::string service_;
  std::string instance_;
  std::int64_t started_ns_;
  std::string last_error_;
  std::uint64_t heartbeat_ = 0;
  std::int64_t last_ns_ = 0;
  std::uint64_t last_in_ = 0;
};

/// The status's instance name: --instance when given, else $POGO_PROCESS_NAME (pogo launch sets it to the process's
/// name in the launch file), else the service's own name.
std::string instance_name(const std::string& option, const std::string& service);

struct ServiceContext {
  std::string name;
  config::ParamFile& params;
  dds::Participant& participant;
  std::shared_ptr<spdlog::logger> log;
  StatusReporter& status;
  /// The other services' clocks against this one's: call clock.take(now, status) at every wake (clock_sync.hpp).
  ClockSync& clock;
  int domain_id = 0;  ///< the graph's DDS domain (--domain, else $POGO_DOMAIN, else 0)
  std::string instance;  ///< this process among the service's (instance_name); the key of its */frame samples
  LogForwarder* logs = nullptr;  ///< the log lines queued for pogo/log, sent at the end of each wake (end_wake)
};

struct ServiceSpec {
  std::string name;            ///< e.g. pogo-estimator
  std::string description;
  std::string default_config;  ///< file under deploy/, used when --config is not given
  std::function<void(CLI::App&)> add_options;  ///< service-specific options (may be empty)
  std::function<int(ServiceContext&)> run;
  bool raw_endpoints = false;  ///< the service reads topics raw (see StatusReporter)
  /// The identity idl/graph.txt declares for this run, from its parameters (empty function: `name`): the endpoints it
  /// may make, and the DDS Security identity it authenticates as unless --identity names another. A service whose
  /// parameters widen what it writes (the live view with control.enabled) runs as a wider identity only then.
  std::function<std::string(const config::ParamFile&)> declared_identity = {};
};

/// Parses the command line, sets everything up and runs spec.run; returns the process exit code.
/// Configuration errors give a one-line message and exit 2; runtime failures exit 1.
int service_main(int argc, char** argv, const ServiceSpec& spec);

/// Throws std::invalid_argument when `vehicles` configured vehicles would not fit the instances a DDS
/// endpoint of this service holds (its profile's resource limits): no configured vehicle may be cut off.
void require_instances(std::size_t vehicles, std::int32_t max_instances, const std::string& what);

/// The folder of the shipped deploy/ files ($POGO_DEPLOY_DIR, else the source tree's deploy/).
std::string deploy_dir();

}  // namespace pogo::service
