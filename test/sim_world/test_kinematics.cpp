// Differential-drive limits and the waypoint follower.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "centibots/world/kinematics.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

TEST(WorldKinematics, CommandIsClampedAndRampedByAcceleration) {
  const DriveLimits l{0.75, 0.5, 1.0, 2.0};
  Twist v{};
  const double dt = 0.1;
  for (int k = 0; k < 40; ++k) {
    const Twist next = limit_twist({5.0, -9.0}, v, l, dt);
    EXPECT_LE(std::abs(next.v_mps - v.v_mps), l.max_accel_mps2 * dt + 1e-12);
    EXPECT_LE(std::abs(next.w_radps - v.w_radps), l.max_angular_accel_radps2 * dt + 1e-12);
    EXPECT_LE(std::abs(next.v_mps), l.max_speed_mps + 1e-12);
    EXPECT_LE(std::abs(next.w_radps), l.max_turn_rate_radps + 1e-12);
    v = next;
  }
  EXPECT_DOUBLE_EQ(v.v_mps, l.max_speed_mps);
  EXPECT_DOUBLE_EQ(v.w_radps, -l.max_turn_rate_radps);
}

TEST(WorldKinematics, ArcIntegrationMatchesManySmallSteps) {
  const Pose2d start{1.0, 2.0, 0.3};
  const Twist t{0.6, 0.8};
  const Pose2d exact = integrate_pose(start, t, 2.0);
  Pose2d fine = start;
  for (int k = 0; k < 20000; ++k) {
    fine = integrate_pose(fine, {t.v_mps, 0.0}, 1e-4);
    fine.yaw_rad += t.w_radps * 1e-4;
  }
  EXPECT_NEAR(exact.x_m, fine.x_m, 1e-3);
  EXPECT_NEAR(exact.y_m, fine.y_m, 1e-3);
  EXPECT_NEAR(wrap_angle(exact.yaw_rad - fine.yaw_rad), 0.0, 1e-6);
  // A full circle returns to the start.
  const Pose2d circle = integrate_pose(start, {0.5, 1.0}, 2.0 * M_PI);
  EXPECT_NEAR(circle.x_m, start.x_m, 1e-9);
  EXPECT_NEAR(circle.y_m, start.y_m, 1e-9);
}

TEST(WorldKinematics, CarriedHeadingMatchesTheYawOverManySteps) {
  // The world turns a heading vector along with the pose instead of taking sin/cos of the
  // yaw each step; over a thousand mixed turns it must agree with the pose it carries and
  // give the same positions as the yaw-based integration.
  Pose2d carried{1.0, 2.0, 3.0};
  Pose2d fresh = carried;
  Eigen::Vector2d heading = heading_of(carried);
  for (int k = 0; k < 1000; ++k) {
    // Small turns (the series path), large ones (libm) and straight runs.
    const Twist t{0.5, k % 7 == 0 ? 0.0 : (k % 5 == 0 ? 4.0 : 1.2 * std::sin(0.01 * k))};
    carried = integrate_pose(carried, t, 0.1, heading);
    fresh = integrate_pose(fresh, t, 0.1);
    ASSERT_NEAR(heading.x(), std::cos(carried.yaw_rad), 1e-12) << k;
    ASSERT_NEAR(heading.y(), std::sin(carried.yaw_rad), 1e-12) << k;
  }
  EXPECT_NEAR(carried.x_m, fresh.x_m, 1e-9);
  EXPECT_NEAR(carried.y_m, fresh.y_m, 1e-9);
  EXPECT_NEAR(wrap_angle(carried.yaw_rad - fresh.yaw_rad), 0.0, 1e-12);
}

TEST(WorldKinematics, WorldRespectsTypeLimitsAndReachesWaypoints) {
  auto w = test::make_world(test::box_grid(200, 200));
  const RobotTypeConfig type = amigobot();
  ASSERT_TRUE(w->add_robot(1, type, {1.0, 1.0, 0.0}));
  const std::vector<Eigen::Vector2d> path{{8.0, 1.0}, {8.0, 8.0}, {2.0, 6.0}};
  ASSERT_TRUE(w->set_waypoints(1, path));
  Twist prev{};
  for (int k = 0; k < 600 && !w->robot(1)->waypoints_done; ++k) {
    w->step();
    const auto s = *w->robot(1);
    EXPECT_LE(std::abs(s.velocity.v_mps), type.max_speed_mps + 1e-9);
    EXPECT_LE(std::abs(s.velocity.w_radps), type.max_turn_rate_radps + 1e-9);
    EXPECT_LE(std::abs(s.velocity.v_mps - prev.v_mps), type.max_accel_mps2 * w->dt_s() + 1e-9);
    prev = s.velocity;
  }
  const auto s = *w->robot(1);
  EXPECT_TRUE(s.waypoints_done);
  EXPECT_LE((s.pose.position() - path.back()).norm(), type.waypoint_tolerance_m + 1e-9);
}

TEST(WorldKinematics, VelocityCommandDrivesStraightAtTheLimit) {
  auto w = test::make_world(test::box_grid(400, 100));
  ASSERT_TRUE(w->add_robot(7, amigobot(), {1.0, 2.5, 0.0}));
  ASSERT_TRUE(w->set_velocity(7, {10.0, 0.0}));
  w->step_for(10.0);
  const auto s = *w->robot(7);
  EXPECT_NEAR(s.pose.y_m, 2.5, 1e-9);
  EXPECT_NEAR(s.velocity.v_mps, amigobot().max_speed_mps, 1e-9);
  // Accelerating at a then cruising: distance = v*T - v^2 / (2a).
  const double v = amigobot().max_speed_mps;
  const double a = amigobot().max_accel_mps2;
  EXPECT_NEAR(s.pose.x_m - 1.0, v * 10.0 - v * v / (2.0 * a), 0.05);
  EXPECT_FALSE(w->set_velocity(99, {1.0, 0.0}));
}

TEST(WorldKinematics, PauseStopsTheClock) {
  auto w = test::make_world(test::box_grid(100, 100));
  w->step();
  const double t = w->time_s();
  w->pause();
  EXPECT_FALSE(w->step());
  EXPECT_EQ(w->time_s(), t);
  w->resume();
  EXPECT_TRUE(w->step());
  EXPECT_NEAR(w->time_s(), t + w->dt_s(), 1e-12);
}

}  // namespace
}  // namespace centibots::world
