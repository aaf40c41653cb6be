#pragma once
// What a service says about itself (the Jini service item of the paper, section 4).
// DDS-free: the registry logic and its tests use it without a participant.
#include <string>
#include <vector>

#include "centibots/common/config.hpp"

namespace centibots {

enum class RadioLocation { kNone, kRobot, kCommandCenter };
const char* to_string(RadioLocation r);

struct ServiceInfo {
  std::string kind;                       ///< robot_agent, dispatcher, commander, ...
  int id = 0;                             ///< robot id, or instance id of a service
  std::string name;                       ///< e.g. "robot-17"
  int team = -1;                          ///< -1: no team
  std::vector<std::string> capabilities;  ///< e.g. "camera", "role:mapper"
  RadioLocation radio_location = RadioLocation::kNone;
  int radio_id = -1;                      ///< radio-plane address; -1 without a radio
  int pid = 0;
  std::string host;
  double started_wall_s = 0.0;            ///< seconds since the Unix epoch
  std::uint32_t sequence_number = 0;      ///< heartbeat count
  double lease_s = 0.0;                   ///< silent this long means gone

  /// "<kind>/<id>": unique among live services.
  [[nodiscard]] std::string key() const { return kind + "/" + std::to_string(id); }
};

/// Liveness settings shared by announcers and registries: the `registry` config section.
struct RegistryConfig {
  /// Wall seconds between heartbeats of an announcer.
  double heartbeat_period_s = 1.0;
  /// A service silent this long (wall seconds) has left. 3.5 heartbeats: tolerates two
  /// lost best-effort samples and a scheduling hiccup.
  double lease_s = 3.5;
  /// While a service is new (its first `settle_s` seconds in a view) the lease is at least
  /// this long: 200 processes starting on 2 cores delay heartbeats (DDS_NOTES pitfall 3).
  double startup_lease_s = 12.0;
  double settle_s = 20.0;
  /// How often a registry looks for expired leases.
  double sweep_period_s = 0.25;
  /// If a sweep comes this late, the registry's own process was starved: nobody is removed
  /// for one lease after it, since the silence may be ours, not theirs.
  double starvation_gap_s = 1.5;
};

RegistryConfig read_registry_config(ConfigReader& r);

}  // namespace centibots
