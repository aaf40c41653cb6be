#pragma once
// Plain value types shared by the world model: ids, poses, velocities.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace centibots::world {

using RobotId = std::uint32_t;
/// A radio node: robots use their RobotId, base stations have configured ids of their own.
using NodeId = std::uint32_t;
/// An object the cameras can see: the OOI or an intruder.
using TargetId = std::uint32_t;

struct Pose2d {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  [[nodiscard]] Eigen::Vector2d position() const { return {x_m, y_m}; }
};

/// Body-frame velocity of a differential-drive robot.
struct Twist {
  double v_mps = 0.0;    ///< forward speed
  double w_radps = 0.0;  ///< turn rate, counter-clockwise positive
};

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a_rad) {
  // Angles in the world are at most a few turns off; the loop beats std::remainder there.
  if (a_rad > M_PI || a_rad <= -M_PI) {
    if (std::abs(a_rad) > 64.0 * M_PI) a_rad = std::remainder(a_rad, 2.0 * M_PI);
    while (a_rad > M_PI) a_rad -= 2.0 * M_PI;
    while (a_rad <= -M_PI) a_rad += 2.0 * M_PI;
  }
  return a_rad;
}

}  // namespace centibots::world
