#pragma once
// How a process joins DDS: the `dds` section of a config file.
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"

namespace centibots {

struct DiscoveryServerAddress {
  std::string ip = "127.0.0.1";
  int port = 11811;
  /// The server's id (fast-discovery-server -i ID), which fixes its GUID prefix.
  int server_id = 0;
};

struct DdsConfig {
  int domain_id = 0;
  /// Explicit participant id (pitfall 2 of DDS_NOTES: automatic ids run out near 100
  /// processes per host). Unset means automatic, with `participant_id_tries` attempts.
  std::optional<int> participant_id;
  int participant_id_tries = 400;
  /// Client of this Discovery Server; unset means simple (multicast) discovery.
  std::optional<DiscoveryServerAddress> discovery_server;
  /// UDP interfaces; loopback only by default so nothing leaves the machine (pitfall 4).
  /// An empty list means every interface (for real networks).
  std::vector<std::string> udp_interfaces{"127.0.0.1"};
  /// Shared-memory transport between processes on one host.
  bool shared_memory = true;
  /// XML QoS profiles; unset means the file shipped in config/qos.
  std::optional<std::string> qos_profiles_file;
  /// Sizes reader resource limits (pitfall 1: small default max_instances).
  int max_robots = 256;
  /// Participant lease: how long the DDS layer keeps a silent peer. Liveness of services is
  /// the registry's heartbeat, which is faster; this only reclaims endpoints.
  double participant_lease_s = 20.0;
};

/// Reads the `dds` section; "ip:port" strings are accepted for discovery_server.
DdsConfig read_dds_config(ConfigReader& r);
/// Parses "ip:port" or "ip:port:id"; nullopt when malformed.
std::optional<DiscoveryServerAddress> parse_discovery_server(const std::string& text);

}  // namespace centibots
