#include <gtest/gtest.h>

#include <thread>

#include "centibots/common/clock.hpp"

namespace centibots {
namespace {

TEST(WallClock, SleepsUntilTheDeadlineAndStopsEarly) {
  WallClock c;
  std::atomic<bool> stop{false};
  const double t0 = c.now_s();
  EXPECT_TRUE(c.sleep_until(t0 + 0.05, stop));
  EXPECT_GE(c.now_s(), t0 + 0.05);
  stop = true;
  EXPECT_FALSE(c.sleep_for(100.0, stop));
}

TEST(SimClock, FollowsSamplesAndNeverGoesBackward) {
  SimClockFollower c(SimClockFollower::Mode::kSimOnly, 0.5);
  EXPECT_FALSE(c.is_sim_time());
  c.on_sample(10.0, 1.0, false);
  EXPECT_TRUE(c.is_sim_time());
  const double a = c.now_s();
  EXPECT_GE(a, 10.0);
  EXPECT_LE(a, 10.5);  // extrapolation is capped
  c.on_sample(9.0, 1.0, false);  // a late, older sample
  EXPECT_GE(c.now_s(), a);
  c.on_sample(20.0, 50.0, true);
  EXPECT_DOUBLE_EQ(c.now_s(), 20.0);  // paused: no extrapolation
}

TEST(SimClock, SleeperWakesWhenSimTimePassesTheDeadline) {
  SimClockFollower c(SimClockFollower::Mode::kSimOnly, 0.0);
  std::atomic<bool> stop{false};
  std::atomic<bool> woke{false};
  std::thread sleeper([&] { woke = c.sleep_until(5.0, stop); });
  c.on_sample(1.0, 1.0, false);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(woke.load());
  c.on_sample(5.0, 1.0, false);
  sleeper.join();
  EXPECT_TRUE(woke.load());
}

TEST(SimClock, SimOnlySleepersWaitForTheFirstSampleAndStopWorks) {
  SimClockFollower c(SimClockFollower::Mode::kSimOnly);
  std::atomic<bool> stop{false};
  std::atomic<int> result{-1};
  std::thread sleeper([&] { result = c.sleep_until(0.0, stop) ? 1 : 0; });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(result.load(), -1);
  stop = true;
  c.wake_all();
  sleeper.join();
  EXPECT_EQ(result.load(), 0);
}

TEST(SimClock, AutoModeIsWallTimeUntilASampleArrives) {
  SimClockFollower c(SimClockFollower::Mode::kAuto);
  EXPECT_GT(c.now_s(), 1.6e9);  // seconds since the epoch
  c.on_sample(3.0, 1.0, true);
  EXPECT_DOUBLE_EQ(c.now_s(), 3.0);
}

TEST(PeriodicTimer, TicksAtTheSimPeriod) {
  SimClockFollower c(SimClockFollower::Mode::kSimOnly, 0.0);
  c.on_sample(0.0, 1.0, false);
  std::atomic<bool> stop{false};
  PeriodicTimer timer(c, 1.0);
  std::atomic<int> ticks{0};
  std::thread t([&] {
    while (timer.wait(stop)) ++ticks;
  });
  for (int i = 1; i <= 10; ++i) {
    c.on_sample(i * 0.5, 1.0, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  stop = true;
  c.wake_all();
  t.join();
  EXPECT_EQ(ticks.load(), 5);  // 5 sim seconds at 1 Hz
}

}  // namespace
}  // namespace centibots
