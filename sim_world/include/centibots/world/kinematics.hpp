#pragma once
// Differential-drive kinematics with speed, acceleration and turn-rate limits, and a simple
// waypoint follower (turn toward the next waypoint, drive when roughly facing it, brake so
// as to stop on the last one). Collisions are not handled here (see world_motion).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "centibots/world/types.hpp"

namespace centibots::world {

struct DriveLimits {
  double max_speed_mps = 0.75;
  double max_accel_mps2 = 0.5;
  double max_turn_rate_radps = 1.75;
  double max_angular_accel_radps2 = 1.75;
};

/// The twist actually reached after `dt_s` when `current` chases `command`: the command is
/// clamped to the speed and turn-rate limits, then approached at most at the accelerations.
Twist limit_twist(const Twist& command, const Twist& current, const DriveLimits& limits,
                  double dt_s);

/// (cos yaw, sin yaw): the heading as a unit vector.
Eigen::Vector2d heading_of(const Pose2d& pose);

/// Exact integration of a constant twist over dt (a circular arc, or a line when w = 0).
Pose2d integrate_pose(const Pose2d& pose, const Twist& twist, double dt_s);
/// The same, given `heading` = heading_of(pose) and turning it to the new pose's heading;
/// no trigonometric call for the small turns of a tick. A caller that carries the heading
/// from step to step should re-anchor it now and then (rounding accumulates, ~1e-16 a step).
Pose2d integrate_pose(const Pose2d& pose, const Twist& twist, double dt_s,
                      Eigen::Vector2d& heading);

/// Follows a list of waypoints; produces velocity commands for limit_twist.
class WaypointFollower {
 public:
  WaypointFollower() = default;
  WaypointFollower(std::vector<Eigen::Vector2d> waypoints, double tolerance_m)
      : waypoints_(std::move(waypoints)), tolerance_m_(tolerance_m) {}

  /// The command toward the current waypoint; advances past waypoints within tolerance.
  Twist command(const Pose2d& pose, const DriveLimits& limits);
  /// The same with `heading` = heading_of(pose) already at hand.
  Twist command(const Pose2d& pose, const Eigen::Vector2d& heading, const DriveLimits& limits);
  [[nodiscard]] bool done() const { return next_ >= waypoints_.size(); }
  [[nodiscard]] std::size_t next_index() const { return next_; }
  [[nodiscard]] const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  double tolerance_m_ = 0.1;
  std::size_t next_ = 0;
};

}  // namespace centibots::world
