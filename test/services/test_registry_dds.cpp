#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include <centibots_idl/Registry.h>
#include <centibots_idl/RegistryPubSubTypes.h>

#include "centibots/services/registry.hpp"
#include "centibots/services/topic_names.hpp"
#include "dds_test_support.hpp"

namespace centibots {
namespace {

using testing_support::eventually;
using testing_support::private_participant;

RegistryConfig fast_config() {
  RegistryConfig c;
  c.heartbeat_period_s = 0.2;
  c.lease_s = 1.0;
  c.startup_lease_s = 1.0;
  c.settle_s = 0.0;
  c.sweep_period_s = 0.1;
  c.starvation_gap_s = 0.8;
  return c;
}

ServiceInfo robot(int id) {
  ServiceInfo i;
  i.kind = "robot_agent";
  i.id = id;
  i.name = "robot-" + std::to_string(id);
  i.capabilities = {"camera", "role:explorer"};
  i.radio_location = RadioLocation::kRobot;
  i.radio_id = id;
  i.pid = 4000 + id;
  i.team = 2;
  return i;
}

TEST(RegistryOverDds, ViewSeesAnnouncersJoinWithTheirDetailsAndLeaveOnGoodbye) {
  auto base = private_participant("base");
  std::mutex m;
  std::vector<RegistryChange> changes;
  ServiceRegistry registry(*base, fast_config(), [&](const RegistryChange& c) {
    std::lock_guard lock(m);
    changes.push_back(c);
  });
  auto p1 = private_participant("r1");
  auto p2 = private_participant("r2");
  auto a1 = std::make_unique<ServiceAnnouncer>(*p1, robot(1), fast_config());
  auto a2 = std::make_unique<ServiceAnnouncer>(*p2, robot(2), fast_config());
  ASSERT_TRUE(eventually([&] { return registry.size() == 2; }));
  const auto entries = registry.list();
  EXPECT_EQ(entries[0].info.name, "robot-1");
  EXPECT_EQ(entries[0].info.capabilities, (std::vector<std::string>{"camera", "role:explorer"}));
  EXPECT_EQ(entries[0].info.radio_location, RadioLocation::kRobot);
  EXPECT_EQ(entries[0].info.team, 2);

  a2.reset();  // clean shutdown: dispose, gone before any lease could expire
  ASSERT_TRUE(eventually([&] { return !registry.contains("robot_agent/2"); }));
  EXPECT_TRUE(registry.contains("robot_agent/1"));
  std::lock_guard lock(m);
  ASSERT_GE(changes.size(), 3U);
  EXPECT_EQ(changes.back().kind, RegistryChange::Kind::kLeft);
}

TEST(RegistryOverDds, SilentServiceLeavesAfterItsLeaseWhileItsParticipantLives) {
  auto base = private_participant("base");
  std::mutex m;
  std::vector<RegistryChange> changes;
  ServiceRegistry registry(*base, fast_config(), [&](const RegistryChange& c) {
    std::lock_guard lock(m);
    changes.push_back(c);
  });
  // A hung process: its participant (and DDS lease) lives on, but it stopped heartbeating,
  // exactly what a SIGKILLed process looks like until the 20 s DDS lease runs out.
  auto hung = private_participant("hung");
  auto* topic = hung->topic<msg::ServiceAnnouncementPubSubType>(topics::kServiceAnnouncements);
  auto* writer = hung->make_writer(topic, "announcement_writer");
  msg::ServiceAnnouncement a;
  a.service_key("robot_agent/9");
  a.kind("robot_agent");
  a.id(9);
  a.lease_s(1.0);
  ASSERT_TRUE(eventually([&] { return registry.contains("robot_agent/9"); }, 20.0, [&] {
    if (!registry.contains("robot_agent/9")) writer->write(&a);
  }));
  ASSERT_TRUE(eventually([&] { return !registry.contains("robot_agent/9"); }));
  std::lock_guard lock(m);
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().kind, RegistryChange::Kind::kLeft);
  EXPECT_EQ(changes.back().reason, "lease expired");
}

TEST(RegistryOverDds, AViewThatComesLaterSeesAnAnnouncerBeforeItsNextHeartbeat) {
  // The announcer's first heartbeat goes out before any view exists, and the next one is a
  // minute away: only the heartbeat it sends when the view's reader matches can show it.
  RegistryConfig slow = fast_config();
  slow.heartbeat_period_s = 60.0;
  slow.lease_s = 120.0;
  slow.startup_lease_s = 120.0;
  auto p1 = private_participant("r1");
  ServiceAnnouncer announcer(*p1, robot(1), slow);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto base = private_participant("base");
  ServiceRegistry registry(*base, slow);
  EXPECT_TRUE(eventually([&] { return registry.contains("robot_agent/1"); }, 20.0));
}

}  // namespace
}  // namespace centibots
