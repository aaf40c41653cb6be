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

// ---- WaypointFollower
namespace {
/// Shortest time to turn by `angle_rad` from rest to rest: full angular acceleration, then
/// (for long turns) the turn-rate limit, then full deceleration.
double turn_time_s(double angle_rad, const DriveLimits& l) {
  const double a = std::abs(angle_rad);
  const double w = l.max_turn_rate_radps;
  const double alpha = l.max_angular_accel_radps2;
  if (a * alpha <= w * w) return 2.0 * std::sqrt(a / alpha);
  return a / w + w / alpha;
}
}  // namespace

WaypointFollower::WaypointFollower(std::vector<Eigen::Vector2d> waypoints, double tolerance_m)
    : waypoints_(std::move(waypoints)), tolerance_m_(tolerance_m) {
  const std::size_t n = waypoints_.size();
  leg_m_.assign(n, 0.0);
  turn_rad_.assign(n, 0.0);
  for (std::size_t j = 0; j + 1 < n; ++j) leg_m_[j] = (waypoints_[j + 1] - waypoints_[j]).norm();
  for (std::size_t j = 1; j + 1 < n; ++j) {
    turn_rad_[j] = turn_between(j, waypoints_[j] - waypoints_[j - 1]);
  }
}

double WaypointFollower::turn_between(std::size_t j, const Eigen::Vector2d& in) const {
  const Eigen::Vector2d out = waypoints_[j + 1] - waypoints_[j];
  const double cross = in.x() * out.y() - in.y() * out.x();
  return std::abs(std::atan2(cross, in.dot(out)));
}

double WaypointFollower::turning_speed(double heading_error_rad, double sin_error,
                                       const DriveLimits& l) const {
  const double e = std::abs(heading_error_rad);
  if (e >= kTurnInPlaceRad) return 0.0;
  // While the error is turned away (in turn_time_s, falling from e to 0) the robot moves
  // sideways off the line it should be on at about v sin(e) / 2 on average.
  const double drift_s = 0.5 * turn_time_s(e, l) * std::abs(sin_error);
  if (drift_s * l.max_speed_mps <= tolerance_m_) return l.max_speed_mps;
  return tolerance_m_ / drift_s;
}

void WaypointFollower::cache_corner_speeds(const DriveLimits& l) {
  cached_limits_ = l;
  // command()'s turn rate at an error of pi/2, the least an aim point behind can have (both
  // bounds grow with the error, and rounding keeps that order).
  const double e = kTurnInPlaceRad;
  full_turn_behind_ =
      l.max_turn_rate_radps <= std::sqrt(2.0 * kAccelMargin * l.max_angular_accel_radps2 * e) &&
      l.max_turn_rate_radps <= kTurnGain * e;
  corner_speed_.assign(waypoints_.size(), 0.0);
  for (std::size_t j = 0; j + 1 < waypoints_.size(); ++j) {
    corner_speed_[j] = turning_speed(turn_rad_[j], std::sin(turn_rad_[j]), l);
    if (turn_rad_[j] > 0.0 && turn_rad_[j] <= kSmoothTurnRad) {
      // A point of a curve: its radius is about the chord length over the turn.
      const double in_m = leg_in_m(j);
      const double radius_m = 0.5 * (in_m + leg_m_[j]) / turn_rad_[j];
      corner_speed_[j] = std::min(corner_speed_[j], kCurveTurnShare * l.max_turn_rate_radps * radius_m);
    }
  }
}

Twist WaypointFollower::command(const Pose2d& pose, const DriveLimits& l) {
  return command(pose, heading_of(pose), l);
}

Twist WaypointFollower::command(const Pose2d& pose, const Eigen::Vector2d& heading,
                                const DriveLimits& l) {
  const Eigen::Vector2d at = pose.position();
  if (!started_) start(at);
  const double tolerance2 = tolerance_m_ * tolerance_m_;
  // A point of a curve also counts as passed once the robot is past it along its leg: on a
  // curve the robot may run a little inside or outside the chords.
  const auto passed = [&] {
    if (next_ + 1 >= waypoints_.size() || turn_rad_[next_] > kSmoothTurnRad) return false;
    // Past the line through it that halves its turn.
    const Eigen::Vector2d& from = leg_start(next_);
    const Eigen::Vector2d w = waypoints_[next_];
    const double in_m = leg_in_m(next_);
    if (in_m <= 0.0 || leg_m_[next_] <= 0.0) return false;
    const Eigen::Vector2d across = (w - from) / in_m + (waypoints_[next_ + 1] - w) / leg_m_[next_];
    return (at - w).dot(across) >= 0.0;
  };
  while (next_ < waypoints_.size() &&
         ((waypoints_[next_] - at).squaredNorm() <= tolerance2 || passed())) {
    ++next_;
  }
  if (done()) return {};
  if (!same_limits(l)) cache_corner_speeds(l);
  // Steer for a point kLookaheadM ahead on the leg (pure pursuit: R. C. Coulter, CMU-RI-TR-
  // 92-01, 1992), not for the waypoint: a robot put off the leg (by a turn, a bump) comes
  // back onto it, and the leg is what the planner checked for clearance; a straight line
  // from off the leg to the waypoint may clip the wall corner the leg grazes.
  const Eigen::Vector2d target = waypoints_[next_];
  const Eigen::Vector2d from = leg_start(next_);
  const double leg_m = leg_in_m(next_);
  Eigen::Vector2d aim = target;
  // The bend of the path itself between the robot's foot on its leg and the aim point: on a
  // curve that much heading error is steady, not to be turned away.
  double path_bend = 0.0;
  if (leg_m > 0.0) {
    const Eigen::Vector2d u = (target - from) / leg_m;
    const double foot = std::max((at - from).dot(u), 0.0);
    const double s = foot + kLookaheadM;
    if (s < leg_m) {
      aim = from + s * u;
    } else {
      double rest = s - leg_m;  // carried on across points of a curve
      for (std::size_t j = next_; j + 1 < waypoints_.size() && turn_rad_[j] <= kSmoothTurnRad; ++j) {
        if (rest < leg_m_[j]) {
          aim = waypoints_[j] + rest * (waypoints_[j + 1] - waypoints_[j]) / leg_m_[j];
          break;
        }
        rest -= leg_m_[j];
        aim = waypoints_[j + 1];
      }
      const Eigen::Vector2d along = aim - (from + std::min(foot, leg_m) * u);
      path_bend = small_atan2(u.x() * along.y() - u.y() * along.x(), u.dot(along));
    }
  }
  const Eigen::Vector2d to = aim - at;
  // The aim point in the robot's frame: how far ahead and to the left it lies.
  const double ahead = heading.dot(to);
  const double left = heading.x() * to.y() - heading.y() * to.x();
  // Behind (ahead < 0) the error is at least pi/2: the robot turns in place, and when the
  // limits make that turn rate the full one for every such error, the command is known
  // without the error's atan2 (the same command: atan2 takes the sign of `left` there).
  if (ahead < 0.0 && full_turn_behind_) return {0.0, std::copysign(l.max_turn_rate_radps, left)};
  const double heading_error = small_atan2(left, ahead);
  const double aim_m = to.norm();
  // Turn so as to stop turning when facing the aim point: no faster than the deceleration
  // allows (sqrt(2 alpha e), with a margin for the tick), proportional near zero.
  const double e = std::abs(heading_error);
  const double w_mag = std::min({l.max_turn_rate_radps,
                                 std::sqrt(2.0 * kAccelMargin * l.max_angular_accel_radps2 * e),
                                 kTurnGain * e});
  const double w = std::copysign(w_mag, heading_error);
  // Speed: slow enough that the heading error is turned away within about the tolerance of
  // sideways drift, and slow enough to brake for every corner ahead down to the speed at
  // which that corner's turn drifts as little, reaching it within tolerance.
  double v = turning_speed(heading_error, aim_m > 0.0 ? left / aim_m : 0.0, l);
  if (path_bend != 0.0 && std::signbit(path_bend) == std::signbit(heading_error) &&
      std::abs(heading_error) < kTurnInPlaceRad) {
    // Only the error beyond the bend: never more than the whole error, and a robot facing
    // away from the aim still turns in place first.
    const double beyond = std::abs(heading_error) > std::abs(path_bend) ? heading_error - path_bend : 0.0;
    v = turning_speed(beyond, std::sin(beyond), l);
  }
  const double two_decel = 2.0 * kAccelMargin * l.max_accel_mps2;
  // Corners farther than a full stop from top speed cannot bind.
  const double horizon_m = l.max_speed_mps * l.max_speed_mps / two_decel;
  double along_m = (target - at).norm();  // path length to waypoint j
  for (std::size_t j = next_; j < waypoints_.size() && v > 0.0; ++j) {
    if (j + 1 == waypoints_.size()) {
      v = std::min(v, std::sqrt(2.0 * l.max_accel_mps2 * along_m));  // stop on the last one
      break;
    }
    // Down to the corner's speed halfway into its tolerance, so the robot still gets there.
    const double to_switch = std::max(0.0, along_m - 0.5 * tolerance_m_);
    v = std::min(v, std::sqrt(corner_speed_[j] * corner_speed_[j] + two_decel * to_switch));
    if (to_switch > horizon_m) break;
    along_m += leg_m_[j];
  }
  return {v, w};
}

void WaypointFollower::start(const Eigen::Vector2d& at) {
  started_ = true;
  start_ = at;
  if (waypoints_.empty()) return;
  start_leg_m_ = (waypoints_.front() - at).norm();
  if (waypoints_.size() > 1 && start_leg_m_ > 0.0) {
    turn_rad_[0] = turn_between(0, waypoints_.front() - at);
  }
}

}  // namespace centibots::world
