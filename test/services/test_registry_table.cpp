#include <cmath>
#include <gtest/gtest.h>

#include "centibots/services/registry_table.hpp"

namespace centibots {
namespace {

ServiceInfo robot(int id, int pid = 1000) {
  ServiceInfo i;
  i.kind = "robot_agent";
  i.id = id;
  i.pid = pid + id;
  i.name = "robot-" + std::to_string(id);
  return i;
}

RegistryConfig config() {
  RegistryConfig c;
  c.heartbeat_period_s = 1.0;
  c.lease_s = 3.0;
  c.startup_lease_s = 10.0;
  c.settle_s = 20.0;
  c.sweep_period_s = 0.25;
  c.starvation_gap_s = 1.5;
  return c;
}

/// Heartbeats every service in `ids` each second from `from` to `to`, sweeping every 0.25 s.
std::vector<RegistryChange> run(RegistryTable& t, const std::vector<int>& ids, double from, double to) {
  std::vector<RegistryChange> changes;
  for (double now = from; now < to; now += 0.25) {
    if (std::fmod(now, 1.0) < 1e-9) {
      for (int id : ids) {
        if (auto c = t.on_announcement(robot(id), now)) changes.push_back(*c);
      }
    }
    for (auto& c : t.sweep(now)) changes.push_back(c);
  }
  return changes;
}

TEST(RegistryTable, JoinsOnceAndNeverRemovesAHeartbeatingService) {
  RegistryTable t(config());
  const auto changes = run(t, {1, 2, 3}, 0.0, 100.0);
  ASSERT_EQ(changes.size(), 3U);
  for (const auto& c : changes) EXPECT_EQ(c.kind, RegistryChange::Kind::kJoined);
  EXPECT_EQ(t.size(), 3U);
}

TEST(RegistryTable, SilentServiceLeavesWithinItsLeaseOnceSettled) {
  RegistryTable t(config());
  run(t, {1, 2}, 0.0, 30.0);  // settled: past settle_s
  const auto changes = run(t, {1}, 30.0, 40.0);
  ASSERT_EQ(changes.size(), 1U);
  EXPECT_EQ(changes[0].kind, RegistryChange::Kind::kLeft);
  EXPECT_EQ(changes[0].info.id, 2);
  EXPECT_EQ(changes[0].reason, "lease expired");
  // Last heartbeat at t = 29; gone after the 3 s lease, within one sweep period.
  EXPECT_GT(changes[0].time_s, 29.0 + 3.0);
  EXPECT_LE(changes[0].time_s, 29.0 + 3.0 + 0.25 + 1e-9);
}

TEST(RegistryTable, NewServicesGetTheLongerStartupLease) {
  RegistryTable t(config());
  run(t, {1, 2}, 0.0, 3.0);  // 2 seen at 0, 1, 2 then silent
  auto changes = run(t, {1}, 3.0, 30.0);
  ASSERT_EQ(changes.size(), 1U);
  EXPECT_GT(changes[0].time_s, 2.0 + 10.0);  // startup lease, not the 3 s lease
  EXPECT_LE(changes[0].time_s, 2.0 + 10.0 + 0.25 + 1e-9);
}

TEST(RegistryTable, StarvedRegistryRemovesNobodyForALease) {
  RegistryTable t(config());
  run(t, {1, 2}, 0.0, 30.0);
  // Our own process was not scheduled for 5 s: nobody's heartbeat could be read.
  EXPECT_TRUE(t.sweep(35.0).empty());
  EXPECT_EQ(t.starved_sweeps(), 1);
  t.on_announcement(robot(1), 35.1);
  t.on_announcement(robot(2), 35.1);
  EXPECT_TRUE(t.sweep(35.2).empty());
  EXPECT_EQ(t.size(), 2U);
}

TEST(RegistryTable, GoodbyeRemovesAtOnceAndUnknownGoodbyeIsIgnored) {
  RegistryTable t(config());
  t.on_announcement(robot(1), 0.0);
  EXPECT_FALSE(t.on_gone("robot_agent/9", "shut down", 0.5).has_value());
  const auto c = t.on_gone("robot_agent/1", "shut down", 1.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->kind, RegistryChange::Kind::kLeft);
  EXPECT_EQ(t.size(), 0U);
}

TEST(RegistryTable, RestartedProcessIsANewJoin) {
  RegistryTable t(config());
  EXPECT_TRUE(t.on_announcement(robot(1, 1000), 0.0).has_value());
  EXPECT_FALSE(t.on_announcement(robot(1, 1000), 1.0).has_value());
  const auto c = t.on_announcement(robot(1, 2000), 2.0);  // same key, new pid
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->reason, "restarted");
  EXPECT_EQ(t.size(), 1U);
}

TEST(RegistryTable, AnnouncedLeaseLongerThanOursIsHonoured) {
  RegistryTable t(config());
  auto slow = robot(5);
  slow.lease_s = 8.0;
  for (double now = 0; now <= 30; now += 1.0) t.on_announcement(slow, now);
  EXPECT_TRUE(t.sweep(30.0 + 7.0).empty());
  EXPECT_EQ(t.sweep(30.0 + 8.1).size(), 1U);
}

}  // namespace
}  // namespace centibots
