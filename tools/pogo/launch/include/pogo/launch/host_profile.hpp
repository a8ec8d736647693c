#pragma once
// The Fast DDS profiles of one host of a graph spread over hosts (launch_file.hpp hosts: and discovery:), made from
// the launch file and the shipped deploy/dds/profiles.xml, so no host's profile is edited by hand.
//
// What changes from the shipped loopback-only profiles: UDPv4 on the host's address only (interfaceWhiteList), which
// is also every participant's metatraffic and default unicast locator; discovery through the graph's discovery
// servers instead of initial peers: the services are CLIENTs of every server, the tools (pogo_tool) SUPER_CLIENTs (a
// client learns only of the endpoints its own endpoints match: `pogo topic list` has none and must see every one).
// A server host also gets the profile of its server (the file's default profile, which fast-discovery-server -x
// takes): SERVER for the first, BACKUP for the others, each listening on its host's address at the discovery port
// and connected to the other servers. Server i has the GUID prefix 44.53.<i>.<domain>.5f.50.4f.47.4f.44.44.53, which
// every client's server list names. The data-writer and data-reader profiles (QoS) are the shipped ones, copied.
// Nothing is multicast: every locator is a unicast one of the file's addresses.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pogo/launch/launch_file.hpp"

namespace pogo::launch {

/// The name of the process that runs discovery server `index` (0: the SERVER).
std::string discovery_server_name(std::size_t index);

/// The GUID prefix of discovery server `index` in `domain`, dotted hex as Fast DDS's XML writes it.
std::string discovery_server_prefix(std::size_t index, int domain);

/// The profiles XML for `host` of `file` in `domain`; `shipped` is the text of deploy/dds/profiles.xml, whose QoS
/// profiles are copied. Throws std::invalid_argument for a file without hosts, an unknown host, or a shipped file
/// without its QoS profiles.
std::string host_profiles_xml(const LaunchFile& file, const std::string& host, int domain, std::string_view shipped);

/// The discovery server `host` runs (none, or one: servers are on distinct hosts), reading its profile from
/// `profiles` (written from host_profiles_xml) and keeping a BACKUP's database in `state_dir`.
std::vector<ProcessSpec> discovery_server_processes(const LaunchFile& file, const std::string& host, int domain,
                                                    const std::filesystem::path& profiles, const std::filesystem::path& state_dir);

}  // namespace pogo::launch
