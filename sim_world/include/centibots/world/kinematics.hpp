#pragma once
// Differential-drive kinematics with speed, acceleration and turn-rate limits, and a waypoint
// follower that drives through its waypoints (it slows for corners rather than stopping at
// them) and brakes so as to stop on the last one. Collisions are not handled here (see
// world_motion).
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
///
/// It keeps moving through waypoints instead of stopping at each: it steers for a point a
/// little ahead on its leg (pure pursuit, so it comes back onto the leg when put off it),
/// turning as fast as the turn-rate and angular-acceleration limits allow, and drives no
/// faster than lets it turn its heading error away within about `tolerance_m` of sideways
/// drift. Looking ahead along the path, it brakes before each corner to the speed at which
/// that corner's turn drifts as little, so it reaches every waypoint within tolerance and
/// leaves it without swinging wide (waypoints come from a planner on an inflated grid: a
/// wide swing is what takes a body into a door jamb). It turns in place only when the
/// waypoint lies more than 90 degrees off its heading, and stops on the last waypoint.
///
/// Waypoints that turn the path by at most kSmoothTurnRad are points of a curve (a planner's
/// rounded corner, drawn as short chords), not corners: the robot aims across them along the
/// path (pure pursuit tracks a circle exactly), and takes them no faster than the turn-rate
/// limit allows on the curve's radius; only heading error beyond the path's own bend slows it.
/// A point of a curve counts as reached once the robot is past the line halving its turn,
/// within tolerance or not: pushed off a curve, the robot drives on instead of turning back.
class WaypointFollower {
 public:
  WaypointFollower() = default;
  WaypointFollower(std::vector<Eigen::Vector2d> waypoints, double tolerance_m);

  /// The command toward the current waypoint; advances past waypoints within tolerance.
  Twist command(const Pose2d& pose, const DriveLimits& limits);
  /// The same with `heading` = heading_of(pose) already at hand.
  Twist command(const Pose2d& pose, const Eigen::Vector2d& heading, const DriveLimits& limits);
  [[nodiscard]] bool done() const { return next_ >= waypoints_.size(); }
  [[nodiscard]] std::size_t next_index() const { return next_; }
  [[nodiscard]] const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

  /// Beyond this heading error the robot turns in place (driving on would take it away).
  static constexpr double kTurnInPlaceRad = M_PI / 2.0;
  /// Braking and turn deceleration plan with this share of the limits, so that a tick's
  /// discrete steps do not overshoot the planned profile.
  static constexpr double kAccelMargin = 0.8;
  /// Turn rate per radian of heading error near zero error, 1/s.
  static constexpr double kTurnGain = 3.0;
  /// How far ahead along its leg the robot aims (pure pursuit). Shorter cuts corners less
  /// but weaves more; 0.5 m, a few body lengths, did best on the office's doors.
  static constexpr double kLookaheadM = 0.5;
  /// A waypoint turning the path by at most this much is a point of a curve, rad.
  static constexpr double kSmoothTurnRad = 20.0 * M_PI / 180.0;
  /// On a curve, the share of the turn-rate limit the speed may ask for (the rest is left for
  /// steering back onto it).
  static constexpr double kCurveTurnShare = 0.7;

 private:
  /// The turn, in [0, pi], at waypoint j (which has a successor) when coming in along `in`.
  [[nodiscard]] double turn_between(std::size_t j, const Eigen::Vector2d& in) const;
  /// The speed at which turning away `heading_error_rad` (its sine given) from rest drifts
  /// sideways about tolerance_m_ at most; 0 beyond kTurnInPlaceRad.
  [[nodiscard]] double turning_speed(double heading_error_rad, double sin_error,
                                     const DriveLimits& limits) const;
  void cache_corner_speeds(const DriveLimits& limits);
  /// Where the leg into waypoint j begins (the first leg begins where the robot started),
  /// and that leg's length.
  [[nodiscard]] const Eigen::Vector2d& leg_start(std::size_t j) const { return j == 0 ? start_ : waypoints_[j - 1]; }
  [[nodiscard]] double leg_in_m(std::size_t j) const { return j == 0 ? start_leg_m_ : leg_m_[j - 1]; }
  /// The first command: the robot's position there is where the first leg begins.
  void start(const Eigen::Vector2d& at);
  [[nodiscard]] bool same_limits(const DriveLimits& l) const {
    return l.max_speed_mps == cached_limits_.max_speed_mps &&
           l.max_accel_mps2 == cached_limits_.max_accel_mps2 &&
           l.max_turn_rate_radps == cached_limits_.max_turn_rate_radps &&
           l.max_angular_accel_radps2 == cached_limits_.max_angular_accel_radps2;
  }

  std::vector<Eigen::Vector2d> waypoints_;
  double tolerance_m_ = 0.1;
  std::size_t next_ = 0;
  bool started_ = false;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  double start_leg_m_ = 0.0;  ///< from start_ to the first waypoint
  std::vector<double> leg_m_;     ///< [j]: length from waypoint j to j + 1
  std::vector<double> turn_rad_;  ///< [j]: the turn at waypoint j between its two legs
  /// [j]: turning_speed of turn_rad_[j] under cached_limits_ (the limits of a body do not
  /// change, so this is computed once, on the first command).
  std::vector<double> corner_speed_;
  DriveLimits cached_limits_{0.0, 0.0, 0.0, 0.0};
  /// Under cached_limits_, every heading error of pi/2 or more turns at the full turn rate.
  bool full_turn_behind_ = false;
};

}  // namespace centibots::world
