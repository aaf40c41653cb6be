#pragma once
// Test doubles: a body that integrates velocity commands and teleports along waypoints.
#include <cmath>

#include "centibots/robot/devices.hpp"

namespace centibots::robot::test {

class FakeRobot final : public Drive, public Body {
 public:
  void follow(const std::vector<Eigen::Vector2d>& w) override {
    waypoints = w;
    v = 0;
    w_radps = 0;
    ++follow_calls;
  }
  void velocity(double v_mps, double w) override {
    waypoints.clear();
    v = v_mps;
    w_radps = w;
  }
  void stop() override {
    waypoints.clear();
    v = 0;
    w_radps = 0;
    ++stops;
  }
  [[nodiscard]] BodyState state() const override { return s; }
  [[nodiscard]] std::vector<Sighting> camera() const override { return seen; }
  /// One tick of dt: jump to the next waypoint, or integrate the velocity.
  void tick(double dt) {
    if (!waypoints.empty()) {
      s.odometry_pose.x_m = waypoints.front().x();
      s.odometry_pose.y_m = waypoints.front().y();
      waypoints.erase(waypoints.begin());
      s.waypoints_done = waypoints.empty();
      return;
    }
    s.odometry_pose.yaw_rad = std::remainder(s.odometry_pose.yaw_rad + w_radps * dt, 2 * M_PI);
    s.odometry_pose.x_m += v * dt * std::cos(s.odometry_pose.yaw_rad);
    s.odometry_pose.y_m += v * dt * std::sin(s.odometry_pose.yaw_rad);
  }
  BodyState s;
  std::vector<Sighting> seen;
  std::vector<Eigen::Vector2d> waypoints;
  double v = 0;
  double w_radps = 0;
  int follow_calls = 0;
  int stops = 0;
};

/// 10 m x 6 m free room at 0.1 m with a wall at x = 5 m that has a door at y in [2.5, 3.5] m
/// (or no door).
inline OccupancyGrid room(bool door = true) {
  OccupancyGrid g(100, 60, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 100; ++x) {
      const bool border = x == 0 || y == 0 || x == 99 || y == 59;
      const bool wall = x == 50 && !(door && y >= 25 && y < 35);
      if (border || wall) g.set({x, y}, OccupancyGrid::kOccupied);
    }
  }
  return g;
}

}  // namespace centibots::robot::test
