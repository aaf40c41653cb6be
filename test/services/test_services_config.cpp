#include <gtest/gtest.h>

#include "centibots/services/process.hpp"

namespace centibots {
namespace {

TEST(ServicesConfig, DefaultsAreValid) {
  ConfigErrors errors;
  const auto c = read_services_config(YAML::Load("{}"), errors);
  EXPECT_TRUE(errors.empty()) << errors.to_string();
  EXPECT_EQ(c.dds.udp_interfaces, std::vector<std::string>{"127.0.0.1"});
  EXPECT_FALSE(c.dds.discovery_server.has_value());
  EXPECT_FALSE(c.seed.has_value());
}

TEST(ServicesConfig, EveryBadFieldIsReportedWithItsPath) {
  ConfigErrors errors;
  read_services_config(YAML::Load(R"({
    dds: {domain_id: 400, discovery_server: "localhost", max_robots: 0, udp_receive_buffer_bytes: 1000, colour: 1},
    registry: {lease_s: 0.5, heartbeat_period_s: 1},
    radio: {max_body_bytes: 100000},
    clock: sundial,
    seed: -4})"),
                       errors);
  const std::string text = errors.to_string();
  for (const char* expected : {"dds.domain_id:", "dds.discovery_server: expected ip:port", "dds.max_robots:",
                               "dds.udp_receive_buffer_bytes: must be >= 65536", "dds.colour: unknown key", "registry.lease_s:", "radio.max_body_bytes:",
                               "clock: must be one of auto|wall|sim", "seed: expected a non-negative integer"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing '" << expected << "' in:\n" << text;
  }
}

TEST(ServicesConfig, DiscoveryServerAddressesParse) {
  auto a = parse_discovery_server("127.0.0.1:11811");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->port, 11811);
  EXPECT_EQ(a->server_id, 0);
  a = parse_discovery_server("10.0.0.2:12000:3");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->server_id, 3);
  EXPECT_FALSE(parse_discovery_server("127.0.0.1"));
  EXPECT_FALSE(parse_discovery_server(":11811"));
  EXPECT_FALSE(parse_discovery_server("h:70000"));
  EXPECT_FALSE(parse_discovery_server("h:12x"));
  EXPECT_FALSE(parse_discovery_server("h:1:999"));
}

}  // namespace
}  // namespace centibots
