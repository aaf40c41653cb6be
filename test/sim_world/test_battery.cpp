// Battery drain (distance, turning, idle, radio), death, charging.
#include <gtest/gtest.h>

#include "centibots/world/battery.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

TEST(WorldBattery, EveryActivityDrains) {
  const BatteryConfig c;
  const Battery b(c);
  const double idle = b.energy_j({0.0, 0.0, 1.0, 0});
  EXPECT_GT(idle, 0.0);
  EXPECT_GT(b.energy_j({1.0, 0.0, 1.0, 0}), idle);
  EXPECT_GT(b.energy_j({0.0, 1.0, 1.0, 0}), idle);
  EXPECT_GT(b.energy_j({0.0, 0.0, 1.0, 100000}), idle);
}

TEST(WorldBattery, DrivingDrainsFasterThanIdling) {
  auto w = test::make_world(test::box_grid(600, 100));
  ASSERT_TRUE(w->add_robot(1, amigobot(), {1.0, 2.5, 0.0}));
  ASSERT_TRUE(w->add_robot(2, amigobot(), {1.0, 1.0, 0.0}));
  w->set_velocity(1, {0.5, 0.0});
  double last = 1.0;
  for (int k = 0; k < 100; ++k) {
    w->step();
    const double level = w->robot(1)->battery_level;
    EXPECT_LE(level, last);  // monotone without charging
    last = level;
  }
  EXPECT_LT(w->robot(1)->battery_level, w->robot(2)->battery_level);
  EXPECT_LT(w->robot(2)->battery_level, 1.0);
}

TEST(WorldBattery, AnEmptyRobotStopsAndItsRadioDies) {
  RobotTypeConfig type = amigobot();
  type.battery.capacity_j = 100.0;  // dies within seconds of driving
  auto w = test::make_world(test::box_grid(600, 200));
  ASSERT_TRUE(w->add_robot(1, type, {1.0, 5.0, 0.0}));
  ASSERT_TRUE(w->add_robot(2, amigobot(), {3.0, 5.0, M_PI}));
  w->set_velocity(1, {0.5, 0.0});
  w->step();
  RadioFrame f{1, 2, 7, {1, 2, 3}, {}};
  EXPECT_FALSE(w->send(f).dropped.has_value());
  for (int k = 0; k < 1000 && w->robot(1)->alive; ++k) w->step();
  const auto dead = *w->robot(1);
  ASSERT_FALSE(dead.alive);
  EXPECT_EQ(dead.battery_level, 0.0);
  // The dead body stays put and ignores commands.
  EXPECT_FALSE(w->set_velocity(1, {0.5, 0.0}));
  w->step_for(2.0);
  EXPECT_EQ(w->robot(1)->pose.x_m, dead.pose.x_m);
  // Its radio is gone at once: it can neither send nor be reached.
  EXPECT_EQ(w->send(f).dropped, DropReason::kSenderDead);
  EXPECT_EQ(w->send(RadioFrame{2, 1, 7, {1}, {}}).dropped, DropReason::kNoRoute);
  EXPECT_FALSE(w->radio().linked(1, 2));
}

TEST(WorldBattery, KillIsImmediate) {
  auto w = test::make_world(test::box_grid(200, 200));
  ASSERT_TRUE(w->add_robot(1, amigobot(), {2.0, 2.0, 0.0}));
  ASSERT_TRUE(w->add_robot(2, amigobot(), {3.0, 2.0, 0.0}));
  w->step();
  ASSERT_TRUE(w->radio().linked(1, 2));
  ASSERT_TRUE(w->kill(1));
  EXPECT_FALSE(w->radio().linked(1, 2));  // no stale link, even before the next update
  EXPECT_FALSE(w->robot(1)->alive);
}

TEST(WorldBattery, ChargingNearTheCommandCenter) {
  WorldConfig c = test::quiet_config();
  c.charging.enabled = true;
  c.command_center_x_m = 2.0;
  c.command_center_y_m = 2.0;
  auto w = test::make_world(test::box_grid(200, 200), c);
  RobotTypeConfig type = amigobot();
  type.battery.initial_level = 0.5;
  ASSERT_TRUE(w->add_robot(1, type, {2.3, 2.0, 0.0}));  // within the charging radius
  ASSERT_TRUE(w->add_robot(2, type, {8.0, 8.0, 0.0}));  // far away
  w->step_for(60.0);
  EXPECT_GT(w->robot(1)->battery_level, 0.5);
  EXPECT_LT(w->robot(2)->battery_level, 0.5);
}

}  // namespace
}  // namespace centibots::world
