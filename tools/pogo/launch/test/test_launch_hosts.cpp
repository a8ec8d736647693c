// A graph spread over hosts: the hosts:, discovery: and host keys with their errors, the selection of one host's
// processes, and the profiles generated for a host, as Fast DDS itself reads them.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <algorithm>
#include <fastdds/rtps/common/Locator.h>
#include <fstream>
#include <sstream>
#include <string>

#include "launch_test_support.hpp"
#include "pogo/config/param_file.hpp"
#include "pogo/launch/host_profile.hpp"
#include "pogo/launch/launch_file.hpp"

namespace pogo::launch {
namespace {

using config::ParamError;

const std::string kHosts = R"yaml(
graph: lab
hosts:
  mocap: {address: 10.1.0.1}
  control: {address: 10.1.0.2}
discovery:
  servers: [control, mocap]
processes:
  - {name: bridge, host: mocap, command: [/bin/true, "$(address control)"]}
  - {name: controller, host: control, command: [/bin/true]}
  - {name: estimator, host: control, command: [/bin/true]}
)yaml";

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_launch_file(yaml, "lab.yaml", "/tmp");
  } catch (const ParamError& e) {
    return e.what();
  }
  return {};
}

std::string shipped_profiles() {
  std::ifstream in(POGO_DEPLOY_DIR "/dds/profiles.xml");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LaunchHosts, HostsDiscoveryAndEachProcessesHostParse) {
  LaunchFile f = parse_launch_file(kHosts, "lab.yaml", "/tmp");
  ASSERT_EQ(f.hosts.size(), 2u);
  EXPECT_EQ(f.host("control")->address, "10.1.0.2");
  ASSERT_TRUE(f.discovery);
  EXPECT_EQ(f.discovery->servers, (std::vector<std::string>{"control", "mocap"}));
  EXPECT_EQ(f.discovery->port, 11811);
  EXPECT_EQ(f.find("bridge")->host, "mocap");
  apply_identity(f, 3);
  EXPECT_EQ(f.find("bridge")->command[1], "10.1.0.2");
}

TEST(LaunchHosts, ErrorsNameTheKey) {
  const auto with = [](const std::string& from, const std::string& to) {
    std::string y = kHosts;
    y.replace(y.find(from), from.size(), to);
    return y;
  };
  EXPECT_NE(error_of(with("{name: controller, host: control,", "{name: controller,"))
                .find("key 'processes[controller].host': missing: with hosts: every process names its host"),
            std::string::npos);
  EXPECT_NE(error_of(with("host: mocap, command", "host: radio, command")).find("key 'processes[bridge].host': no host named 'radio'"),
            std::string::npos);
  EXPECT_NE(error_of(with("10.1.0.1", "10.1.0.300")).find("key 'hosts.mocap.address': must be an IPv4 address"), std::string::npos);
  EXPECT_NE(error_of(with("10.1.0.1", "10.1.0.2")).find("10.1.0.2 is already the address of host mocap"), std::string::npos);
  EXPECT_NE(error_of(with("servers: [control, mocap]", "servers: [control, radio]")).find("key 'discovery.servers': no host named 'radio'"),
            std::string::npos);
  EXPECT_NE(error_of(with("servers: [control, mocap]", "servers: [control, control]")).find("named twice"), std::string::npos);
  EXPECT_NE(error_of(with("discovery:\n  servers: [control, mocap]\n", "")).find("key 'discovery': missing"), std::string::npos);
  EXPECT_NE(error_of("graph: g\ndiscovery: {servers: [a]}\nprocesses: [{name: a, command: [/bin/true]}]\n").find("only with hosts:"),
            std::string::npos);
  EXPECT_NE(error_of("graph: g\nprocesses: [{name: a, host: x, command: [/bin/true]}]\n").find("key 'processes[a].host': only with hosts:"),
            std::string::npos);
  LaunchFile f = parse_launch_file(with("/bin/true, \"$(address control)\"", "/bin/true, \"$(address radio)\""), "lab.yaml", "/tmp");
  try {
    apply_identity(f, 0);
    FAIL() << "an unknown host's address was substituted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("'$(address radio)' names no host"), std::string::npos) << e.what();
  }
}

TEST(LaunchHosts, AHostStartsItsOwnProcessesAndKnowsTheWholeGraph) {
  const LaunchFile f = parse_launch_file(kHosts, "lab.yaml", "/tmp");
  const Graph g = select_graph(f, {}, {}, {}, "control");
  ASSERT_EQ(g.processes.size(), 2u);
  EXPECT_EQ(g.processes[0].name, "controller");
  EXPECT_EQ(g.processes[1].name, "estimator");
  const auto& env = g.processes[0].env;
  const auto it = std::find_if(env.begin(), env.end(), [](const auto& e) { return e.first == kGraphProcessesVariable; });
  ASSERT_NE(it, env.end());
  EXPECT_EQ(it->second, "bridge controller estimator") << "a process waiting for its readers waits for every host's";
  const auto own = std::find_if(env.begin(), env.end(), [](const auto& e) { return e.first == kProcessNameVariable; });
  ASSERT_NE(own, env.end());
  EXPECT_EQ(own->second, "controller") << "each process is told its own name (its status instance)";
  EXPECT_THROW((void)select_graph(f, {}, {}, {}), std::invalid_argument) << "a graph over hosts needs --host";
  EXPECT_THROW((void)select_graph(f, {}, {}, {}, "radio"), std::invalid_argument);
  const LaunchFile one = parse_launch_file("graph: g\nprocesses: [{name: a, command: [/bin/true]}]\n", "one.yaml", "/tmp");
  EXPECT_THROW((void)select_graph(one, {}, {}, {}, "control"), std::invalid_argument);
}

TEST(LaunchHosts, DiscoveryServersRunOnTheirHostsKeepingTheirDatabaseInTheStateFolder) {
  const LaunchFile f = parse_launch_file(kHosts, "lab.yaml", "/tmp");
  const auto control = discovery_server_processes(f, "control", 2, "/s/control.xml", "/s");
  ASSERT_EQ(control.size(), 1u);
  EXPECT_EQ(control[0].name, "discovery-server-0");
  EXPECT_EQ(control[0].command, (std::vector<std::string>{"fast-discovery-server", "-x", "/s/control.xml"}));
  EXPECT_EQ(control[0].working_dir, "/s");
  EXPECT_EQ(discovery_server_processes(f, "mocap", 2, "/s/m.xml", "/s")[0].name, "discovery-server-1");
  EXPECT_EQ(discovery_server_prefix(1, 2), "44.53.01.02.5f.50.4f.47.4f.44.44.53");
}

TEST(LaunchHosts, TheGeneratedProfileIsUnicastOnTheHostsAddressThroughEveryServer) {
  const LaunchFile f = parse_launch_file(kHosts, "lab.yaml", "/tmp");
  const std::string mocap = host_profiles_xml(f, "mocap", 2, shipped_profiles());
  EXPECT_NE(mocap.find("<discoveryProtocol>BACKUP</discoveryProtocol>"), std::string::npos);
  EXPECT_EQ(mocap.find("multicast"), std::string::npos);
  EXPECT_EQ(mocap.find("127.0.0.1"), std::string::npos) << "nothing of the loopback-only profile is left";
  EXPECT_NE(mocap.find("<data_writer profile_name=\"stream\">"), std::string::npos) << "the shipped QoS profiles are copied";
  EXPECT_THROW((void)host_profiles_xml(f, "radio", 2, shipped_profiles()), std::invalid_argument);
  EXPECT_THROW((void)host_profiles_xml(f, "mocap", 2, "<dds/>"), std::invalid_argument);

  // Read back by Fast DDS itself: the control host's services are CLIENTs of both servers, its tools SUPER_CLIENTs, its
  // server a SERVER listening on the host's address at the domain's port, connected to the BACKUP.
  test::TempDir dir;
  const std::string path = dir.file("control.xml");
  std::ofstream(path) << host_profiles_xml(f, "control", 2, shipped_profiles());
  using eprosima::fastdds::dds::DomainParticipantFactory;
  using eprosima::fastrtps::types::ReturnCode_t;
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  auto* factory = DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(path), ReturnCode_t::RETCODE_OK);
  eprosima::fastdds::dds::DomainParticipantQos qos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("pogo_participant", qos), ReturnCode_t::RETCODE_OK);
  const auto& d = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(d.discoveryProtocol, DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(d.m_DiscoveryServers.size(), 2u);
  std::ostringstream first;
  first << d.m_DiscoveryServers.front().guidPrefix;
  EXPECT_EQ(first.str(), "44.53.00.02.5f.50.4f.47.4f.44.44.53");
  const auto& locator = *d.m_DiscoveryServers.front().metatrafficUnicastLocatorList.begin();
  EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator), "10.1.0.2");
  EXPECT_EQ(locator.port, static_cast<std::uint32_t>(11811 + 128 * 2));
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(factory->get_participant_qos_from_profile("pogo_tool", qos), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol, DiscoveryProtocol_t::SUPER_CLIENT);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.leaseDuration.seconds, 600);
  ASSERT_EQ(factory->get_participant_qos_from_profile("pogo_discovery_server", qos), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol, DiscoveryProtocol_t::SERVER);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.m_DiscoveryServers.size(), 1u);
}

TEST(LaunchHosts, PeersDiscoveryNeedsNoServerAndProbesEveryHost) {
  std::string y = kHosts;
  y.replace(y.find("  servers: [control, mocap]\n"), 28, "  peers: true\n");
  const LaunchFile f = parse_launch_file(y, "lab.yaml", "/tmp");
  ASSERT_TRUE(f.discovery);
  EXPECT_TRUE(f.discovery->peers);
  EXPECT_TRUE(discovery_server_processes(f, "control", 2, "/tmp/p.xml", "/tmp").empty());
  const std::string control = host_profiles_xml(f, "control", 2, shipped_profiles());
  EXPECT_EQ(control.find("multicast"), std::string::npos);
  EXPECT_EQ(control.find("pogo_discovery_server"), std::string::npos);
  test::TempDir dir;
  const std::string path = dir.file("control.xml");
  std::ofstream(path) << control;
  using eprosima::fastdds::dds::DomainParticipantFactory;
  using eprosima::fastrtps::types::ReturnCode_t;
  auto* factory = DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(path), ReturnCode_t::RETCODE_OK);
  eprosima::fastdds::dds::DomainParticipantQos qos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("pogo_participant", qos), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE);
  std::vector<std::string> peers;
  for (const auto& l : qos.wire_protocol().builtin.initialPeersList) peers.push_back(eprosima::fastrtps::rtps::IPLocator::toIPv4string(l));
  EXPECT_EQ(peers, (std::vector<std::string>{"10.1.0.1", "10.1.0.2"}));
  EXPECT_EQ(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.size(), 0u);

  const auto error_with = [&](const std::string& to) {
    std::string e = kHosts;
    e.replace(e.find("  servers: [control, mocap]\n"), 28, to);
    return error_of(e);
  };
  EXPECT_NE(error_with("  peers: false\n").find("key 'discovery.peers': only peers: true"), std::string::npos);
  EXPECT_NE(error_with("  peers: true\n  port: 1\n").find("key 'discovery.peers': peers: true takes no servers or port"), std::string::npos);
}

}  // namespace
}  // namespace pogo::launch
