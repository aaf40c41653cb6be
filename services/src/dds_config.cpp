#include "centibots/services/dds_config.hpp"

#include <charconv>

namespace centibots {

std::optional<DiscoveryServerAddress> parse_discovery_server(const std::string& text) {
  DiscoveryServerAddress a;
  const auto c1 = text.find(':');
  if (c1 == std::string::npos || c1 == 0) return std::nullopt;
  a.ip = text.substr(0, c1);
  const auto c2 = text.find(':', c1 + 1);
  const std::string port = text.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
  auto parse_int = [](const std::string& s, int& out) {
    const auto* end = s.data() + s.size();
    auto [p, ec] = std::from_chars(s.data(), end, out);
    return ec == std::errc() && p == end && !s.empty();
  };
  if (!parse_int(port, a.port) || a.port <= 0 || a.port > 65535) return std::nullopt;
  if (c2 != std::string::npos) {
    if (!parse_int(text.substr(c2 + 1), a.server_id) || a.server_id < 0 || a.server_id > 255) return std::nullopt;
  }
  return a;
}

DdsConfig read_dds_config(ConfigReader& r) {
  DdsConfig c;
  r.get("domain_id", c.domain_id);
  r.get("participant_id", c.participant_id);
  r.get("participant_id_tries", c.participant_id_tries);
  std::optional<std::string> ds;
  r.get("discovery_server", ds);
  if (ds && !ds->empty() && *ds != "none") {
    c.discovery_server = parse_discovery_server(*ds);
    r.require(c.discovery_server.has_value(), "discovery_server",
              "expected ip:port or ip:port:server_id, got '" + *ds + "'");
  }
  r.get("udp_interfaces", c.udp_interfaces);
  r.get("udp_receive_buffer_bytes", c.udp_receive_buffer_bytes);
  r.get("shared_memory", c.shared_memory);
  r.get("qos_profiles_file", c.qos_profiles_file);
  r.get("max_robots", c.max_robots);
  r.get("participant_lease_s", c.participant_lease_s);
  r.require(c.domain_id >= 0 && c.domain_id <= 232, "domain_id",
            "must be in [0, 232], got " + std::to_string(c.domain_id));
  r.require(!c.participant_id || (*c.participant_id >= 0 && *c.participant_id < 1000), "participant_id",
            "must be in [0, 1000), got " + std::to_string(c.participant_id.value_or(-1)));
  r.require(c.participant_id_tries > 0, "participant_id_tries", "must be > 0");
  r.require(c.max_robots > 0, "max_robots", "must be > 0, got " + std::to_string(c.max_robots));
  r.require(c.participant_lease_s > 0, "participant_lease_s", "must be > 0");
  r.require(c.udp_receive_buffer_bytes >= 65536, "udp_receive_buffer_bytes",
            "must be >= 65536 (one largest datagram), got " + std::to_string(c.udp_receive_buffer_bytes));
  return c;
}

}  // namespace centibots
