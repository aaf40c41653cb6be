#include "centibots/world/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace centibots::world {

namespace {
double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

Twist limit_twist(const Twist& command, const Twist& current, const DriveLimits& l, double dt) {
  const double v_target = std::clamp(command.v_mps, -l.max_speed_mps, l.max_speed_mps);
  const double w_target =
      std::clamp(command.w_radps, -l.max_turn_rate_radps, l.max_turn_rate_radps);
  return {approach(current.v_mps, v_target, l.max_accel_mps2 * dt),
          approach(current.w_radps, w_target, l.max_angular_accel_radps2 * dt)};
}

Pose2d integrate_pose(const Pose2d& p, const Twist& t, double dt) {
  const double dyaw = t.w_radps * dt;
  Pose2d out = p;
  // An arc of radius r = v / w turning by dyaw moves the robot along the chord
  // 2 r sin(dyaw / 2), at the mean heading yaw + dyaw / 2: the same displacement as
  // r (sin(yaw + dyaw) - sin yaw, cos yaw - cos(yaw + dyaw)), with one sin/cos pair instead
  // of two (this runs for every robot every tick) and no cancellation for small turns.
  const double chord =
      std::abs(dyaw) < 1e-9 ? t.v_mps * dt : 2.0 * (t.v_mps / t.w_radps) * std::sin(0.5 * dyaw);
  const double mid = p.yaw_rad + 0.5 * dyaw;
  out.x_m += chord * std::cos(mid);
  out.y_m += chord * std::sin(mid);
  out.yaw_rad = wrap_angle(p.yaw_rad + dyaw);
  return out;
}

Twist WaypointFollower::command(const Pose2d& pose, const DriveLimits& l) {
  const Eigen::Vector2d at = pose.position();
  const double tolerance2 = tolerance_m_ * tolerance_m_;
  while (next_ < waypoints_.size() && (waypoints_[next_] - at).squaredNorm() <= tolerance2) {
    ++next_;
  }
  if (done()) return {};
  const Eigen::Vector2d to = waypoints_[next_] - at;
  const double heading_error = wrap_angle(std::atan2(to.y(), to.x()) - pose.yaw_rad);
  // Proportional turn with a gain of 2/s, saturating at the turn-rate limit.
  const double w = std::clamp(2.0 * heading_error, -l.max_turn_rate_radps, l.max_turn_rate_radps);
  // Turn in place when far off heading; otherwise slow down with the heading error.
  constexpr double kDriveCone = M_PI / 3.0;
  double v = std::abs(heading_error) > kDriveCone ? 0.0 : l.max_speed_mps * std::cos(heading_error);
  if (next_ + 1 == waypoints_.size()) {
    // Brake to stop on the last waypoint: v <= sqrt(2 a d).
    v = std::min(v, std::sqrt(2.0 * l.max_accel_mps2 * to.norm()));
  }
  return {v, w};
}

}  // namespace centibots::world
