#include "centibots/world/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace centibots::world {

namespace {
double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

// The per-tick turns and steering errors are small angles, where short Taylor series agree
// with libm to an ulp at a fraction of its cost; larger angles go to libm.
constexpr double kSmallAngle = 0.25;

/// sin x; below 1/4 the series to x^11 (the next term is under 1e-17 of x).
double small_sin(double x) {
  if (std::abs(x) >= kSmallAngle) return std::sin(x);
  const double x2 = x * x;
  return x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 +
              x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800))))));
}

/// cos x; below 1/4 the series to x^12 (the next term is under 1e-17).
double small_cos(double x) {
  if (std::abs(x) >= kSmallAngle) return std::cos(x);
  const double x2 = x * x;
  return 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
               x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600))))));
}

/// atan2(y, x); for a point within atan(1/4) of the +x axis, the series of atan(y / x) to
/// t^25 (the next term is under 1e-17 of t).
double small_atan2(double y, double x) {
  if (!(x > 0.0 && std::abs(y) <= kSmallAngle * x)) return std::atan2(y, x);
  const double t = y / x;
  const double t2 = t * t;
  double sum = 0.0;
  for (int k = 12; k >= 1; --k) {  // t - t^3/3 + t^5/5 - ..., by Horner from t^25
    sum = t2 * ((k % 2 == 0 ? 1.0 : -1.0) / (2.0 * k + 1.0) + sum);
  }
  return t * (1.0 + sum);
}

Eigen::Vector2d rotated(const Eigen::Vector2d& u, double c, double s) {
  return {c * u.x() - s * u.y(), s * u.x() + c * u.y()};
}
}  // namespace

Twist limit_twist(const Twist& command, const Twist& current, const DriveLimits& l, double dt) {
  const double v_target = std::clamp(command.v_mps, -l.max_speed_mps, l.max_speed_mps);
  const double w_target =
      std::clamp(command.w_radps, -l.max_turn_rate_radps, l.max_turn_rate_radps);
  return {approach(current.v_mps, v_target, l.max_accel_mps2 * dt),
          approach(current.w_radps, w_target, l.max_angular_accel_radps2 * dt)};
}

Eigen::Vector2d heading_of(const Pose2d& p) { return {std::cos(p.yaw_rad), std::sin(p.yaw_rad)}; }

Pose2d integrate_pose(const Pose2d& p, const Twist& t, double dt) {
  Eigen::Vector2d heading = heading_of(p);
  return integrate_pose(p, t, dt, heading);
}

Pose2d integrate_pose(const Pose2d& p, const Twist& t, double dt, Eigen::Vector2d& heading) {
  const double dyaw = t.w_radps * dt;
  Pose2d out = p;
  // An arc of radius r = v / w turning by dyaw moves the robot along the chord
  // 2 r sin(dyaw / 2), at the mean heading yaw + dyaw / 2: the same displacement as
  // r (sin(yaw + dyaw) - sin yaw, cos yaw - cos(yaw + dyaw)) without its cancellation for
  // small turns. The mean heading is the heading vector turned by dyaw / 2, and turning it
  // once more gives the new heading: the sine and cosine of the small half-turn are all
  // this needs (it runs for every robot every tick).
  const double half = 0.5 * dyaw;
  const double s = small_sin(half);
  const double c = small_cos(half);
  const double chord = std::abs(dyaw) < 1e-9 ? t.v_mps * dt : 2.0 * (t.v_mps / t.w_radps) * s;
  const Eigen::Vector2d mid = rotated(heading, c, s);
  out.x_m += chord * mid.x();
  out.y_m += chord * mid.y();
  out.yaw_rad = wrap_angle(p.yaw_rad + dyaw);
  heading = rotated(mid, c, s);
  return out;
}

Twist WaypointFollower::command(const Pose2d& pose, const DriveLimits& l) {
  return command(pose, heading_of(pose), l);
}

Twist WaypointFollower::command(const Pose2d& pose, const Eigen::Vector2d& heading,
                                const DriveLimits& l) {
  const Eigen::Vector2d at = pose.position();
  const double tolerance2 = tolerance_m_ * tolerance_m_;
  while (next_ < waypoints_.size() && (waypoints_[next_] - at).squaredNorm() <= tolerance2) {
    ++next_;
  }
  if (done()) return {};
  const Eigen::Vector2d to = waypoints_[next_] - at;
  // The waypoint in the robot's frame: how far ahead and to the left it lies.
  const double ahead = heading.dot(to);
  const double left = heading.x() * to.y() - heading.y() * to.x();
  const double heading_error = small_atan2(left, ahead);
  const double distance = to.norm();
  // Proportional turn with a gain of 2/s, saturating at the turn-rate limit.
  const double w = std::clamp(2.0 * heading_error, -l.max_turn_rate_radps, l.max_turn_rate_radps);
  // Turn in place when far off heading; otherwise slow down with the heading error.
  constexpr double kDriveCone = M_PI / 3.0;
  const double cos_error = distance > 0.0 ? ahead / distance : 1.0;
  double v = std::abs(heading_error) > kDriveCone ? 0.0 : l.max_speed_mps * cos_error;
  if (next_ + 1 == waypoints_.size()) {
    // Brake to stop on the last waypoint: v <= sqrt(2 a d).
    v = std::min(v, std::sqrt(2.0 * l.max_accel_mps2 * distance));
  }
  return {v, w};
}

}  // namespace centibots::world
