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
  /// Kernel receive buffer of each UDP socket (SO_RCVBUF; the kernel caps it at
  /// net.core.rmem_max, 4 MiB here). The OS default (208 KiB) overflowed while 200 robots
  /// started: a base service's socket takes every robot's heartbeat and discovery burst, and
  /// a late receive thread then lost heartbeats (false removals) and discovery data (slow
  /// joins). Memory is only taken while datagrams queue.
  int udp_receive_buffer_bytes = 4 * 1024 * 1024;
  /// Shared-memory transport between processes on one host, besides UDP. Off by default:
  /// with both transports Fast DDS 2.9 sent every user sample over loopback UDP as well as
  /// through shared memory (seen with strace: each heartbeat and clock sample went out
  /// twice), so each delivery woke its reader twice. UDP alone carried the same traffic
  /// for 35-40 % less CPU at 50 robots, 2 MB less RSS per process and nothing left in
  /// /dev/shm after a SIGKILL (issue 2; DDS_NOTES pitfall 5).
  bool shared_memory = false;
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
