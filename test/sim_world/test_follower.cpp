// The waypoint follower: keeps moving through corners within the drive limits, reaches every
// waypoint within tolerance, stays near its legs and comes back onto them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "centibots/world/kinematics.hpp"
#include "centibots/world/robot_type.hpp"
#include "helpers.hpp"

namespace centibots::world {
namespace {

using Vec = Eigen::Vector2d;

constexpr double kDt = 0.1;  // the world's default physics tick
constexpr double kTolerance = 0.1;

DriveLimits amigobot_limits() {
  const RobotTypeConfig t = amigobot();
  return {t.max_speed_mps, t.max_accel_mps2, t.max_turn_rate_radps, t.max_angular_accel_radps2};
}

/// Distance from p to the segment a-b.
double segment_distance(const Vec& p, const Vec& a, const Vec& b) {
  const Vec d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

/// What one drive along a path did, tick by tick.
struct Drive {
  std::vector<Pose2d> poses;
  std::vector<Twist> velocities;
  /// For each waypoint, the robot's closest approach to it before the follower moved on.
  std::vector<double> closest_m;
  bool done = false;
};

/// Runs the follower the way the world does (command, then limit_twist, then integrate),
/// without walls. `kick` may move the robot sideways once, as a bump would.
Drive drive(const std::vector<Vec>& path, Pose2d pose, const DriveLimits& l,
            const std::function<void(Pose2d&, int)>& kick = {}) {
  WaypointFollower f(path, kTolerance);
  Drive out;
  out.closest_m.assign(path.size(), 1e9);
  Twist v{};
  for (int k = 0; k < 2000; ++k) {
    const std::size_t before = f.next_index();
    const Twist c = f.command(pose, l);
    for (std::size_t j = before; j < f.next_index(); ++j)
      out.closest_m[j] = std::min(out.closest_m[j], (path[j] - pose.position()).norm());
    if (f.done()) {
      out.done = true;
      break;
    }
    out.closest_m[f.next_index()] =
        std::min(out.closest_m[f.next_index()], (path[f.next_index()] - pose.position()).norm());
    v = limit_twist(c, v, l, kDt);
    pose = integrate_pose(pose, v, kDt);
    if (kick) kick(pose, k);
    out.poses.push_back(pose);
    out.velocities.push_back(v);
  }
  return out;
}

/// Every step of a drive keeps the limits: speed, turn rate and both accelerations.
void expect_within_limits(const Drive& d, const DriveLimits& l) {
  Twist prev{};
  for (std::size_t k = 0; k < d.velocities.size(); ++k) {
    const Twist& v = d.velocities[k];
    EXPECT_LE(std::abs(v.v_mps), l.max_speed_mps + 1e-12) << k;
    EXPECT_LE(std::abs(v.w_radps), l.max_turn_rate_radps + 1e-12) << k;
    EXPECT_LE(std::abs(v.v_mps - prev.v_mps), l.max_accel_mps2 * kDt + 1e-12) << k;
    EXPECT_LE(std::abs(v.w_radps - prev.w_radps), l.max_angular_accel_radps2 * kDt + 1e-12) << k;
    prev = v;
  }
}

Vec turned(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

TEST(WorldFollower, TurnsTowardTheWaypointAndSlowsWithTheBearing) {
  // Waypoints all around a robot facing +x: the turn has the bearing's sign within the
  // limits; the speed is the top speed dead ahead, falls as the bearing grows and is zero
  // (a turn in place) once the waypoint lies more than 90 degrees off.
  const DriveLimits l = amigobot_limits();
  const Pose2d pose{1.0, 1.0, 0.4};
  double last_v = l.max_speed_mps;
  for (const double bearing : {0.0, 0.05, 0.2, 0.5, 1.0, 1.5, 1.7, 2.5, 3.1}) {
    for (const double sign : {1.0, -1.0}) {
      const Vec goal = pose.position() + 20.0 * turned(pose.yaw_rad + sign * bearing);
      WaypointFollower f({goal}, kTolerance);
      const Twist c = f.command(pose, l);
      EXPECT_LE(std::abs(c.w_radps), l.max_turn_rate_radps + 1e-12) << bearing;
      if (bearing > 0.0) {
        EXPECT_GT(sign * c.w_radps, 0.0) << bearing;
      }
      EXPECT_LE(c.v_mps, last_v + 1e-12) << bearing;
      EXPECT_GE(c.v_mps, 0.0) << bearing;
      if (bearing == 0.0) {
        EXPECT_DOUBLE_EQ(c.v_mps, l.max_speed_mps);
        EXPECT_NEAR(c.w_radps, 0.0, 1e-12);
      }
      if (bearing > M_PI / 2.0) {
        EXPECT_EQ(c.v_mps, 0.0) << bearing;
      }
      if (bearing < M_PI / 2.0) {
        EXPECT_GT(c.v_mps, 0.0) << bearing;
      }
      if (sign < 0.0) last_v = c.v_mps;
    }
  }
}

TEST(WorldFollower, DrivesThroughCornersWithoutStoppingAndWithinTheLimits) {
  const DriveLimits l = amigobot_limits();
  for (const double deg : {20.0, 45.0, 60.0, 90.0}) {
    SCOPED_TRACE(deg);
    const Vec corner(6.0, 0.0);
    const std::vector<Vec> path{corner, corner + 6.0 * turned(deg * M_PI / 180.0)};
    const Drive d = drive(path, {0.0, 0.0, 0.0}, l);
    ASSERT_TRUE(d.done);
    // Every waypoint was reached within tolerance.
    for (const double m : d.closest_m) {
      EXPECT_LE(m, kTolerance);
    }
    expect_within_limits(d, l);
    double corner_speed = l.max_speed_mps;
    bool underway = false;
    for (std::size_t k = 0; k < d.poses.size(); ++k) {
      const Twist& v = d.velocities[k];
      const Vec p = d.poses[k].position();
      // Near its legs all the way: no wide swing past the corner, no cut across it.
      EXPECT_LE(std::min(segment_distance(p, {0.0, 0.0}, path[0]),
                         segment_distance(p, path[0], path[1])),
                1.5 * kTolerance)
          << k;
      underway = underway || v.v_mps > 0.3;
      const bool final_approach = (p - path.back()).norm() < 0.5;
      if (underway && !final_approach) {
        EXPECT_GT(v.v_mps, 0.05) << "stopped at tick " << k;
      }
      if ((p - corner).norm() < 2.0 * kTolerance) corner_speed = std::min(corner_speed, v.v_mps);
    }
    // It slowed for the turn, the more the sharper, but kept going.
    if (deg >= 45.0) {
      EXPECT_LT(corner_speed, 0.75 * l.max_speed_mps);
    }
    EXPECT_GT(corner_speed, 0.05);
  }
}

TEST(WorldFollower, SharperCornersAreTakenSlower) {
  const DriveLimits l = amigobot_limits();
  double last = l.max_speed_mps + 1.0;
  for (const double deg : {10.0, 30.0, 60.0, 85.0}) {
    const Vec corner(6.0, 0.0);
    const Drive d = drive({corner, corner + 6.0 * turned(deg * M_PI / 180.0)}, {0, 0, 0}, l);
    ASSERT_TRUE(d.done);
    double slowest = l.max_speed_mps;
    for (std::size_t k = 0; k < d.poses.size(); ++k) {
      if ((d.poses[k].position() - corner).norm() < 0.5)
        slowest = std::min(slowest, d.velocities[k].v_mps);
    }
    EXPECT_LT(slowest, last) << deg;
    last = slowest;
  }
}

TEST(WorldFollower, TurnsInPlaceForAWaypointBehindAndReversesSharpBends) {
  const DriveLimits l = amigobot_limits();
  // Facing away from the only waypoint: no forward motion until the heading is within 90
  // degrees; then it gets there.
  {
    const Drive d = drive({{-4.0, 0.0}}, {0.0, 0.0, 0.0}, l);
    ASSERT_TRUE(d.done);
    for (std::size_t k = 0; k < d.poses.size(); ++k) {
      if (std::abs(wrap_angle(d.poses[k].yaw_rad - M_PI)) > M_PI / 2.0 + 0.2) {
        EXPECT_LE(d.velocities[k].v_mps, 1e-12) << k;
      }
      EXPECT_GT(d.poses[k].x_m, -4.0 - kTolerance);
      EXPECT_LT(d.poses[k].x_m, kTolerance);  // it never drove off the wrong way
    }
  }
  // A hairpin: out and back along the same line.
  {
    const Drive d = drive({{5.0, 0.0}, {0.0, 0.0}}, {0.0, 0.0, 0.0}, l);
    ASSERT_TRUE(d.done);
    for (const double m : d.closest_m) {
      EXPECT_LE(m, kTolerance);
    }
    for (const Pose2d& p : d.poses) {
      EXPECT_LT(p.x_m, 5.0 + 1.5 * kTolerance);
      EXPECT_LT(std::abs(p.y_m), 1.5 * kTolerance);
    }
  }
}

TEST(WorldFollower, ShortLegsAreAllReachedWithinTolerance) {
  // A door-like zigzag of legs a few body lengths long, then a long one.
  const DriveLimits l = amigobot_limits();
  const std::vector<Vec> path{{2.0, 0.0}, {2.4, 0.4}, {2.4, 1.0},
                              {3.0, 1.2}, {3.2, 1.2}, {8.0, 1.2}};
  const Drive d = drive(path, {0.0, 0.0, 0.0}, l);
  ASSERT_TRUE(d.done);
  ASSERT_EQ(d.closest_m.size(), path.size());
  for (std::size_t j = 0; j < path.size(); ++j) {
    EXPECT_LE(d.closest_m[j], kTolerance) << j;
  }
}

TEST(WorldFollower, ComesBackOntoTheLegInsteadOfCuttingToTheWaypoint) {
  // Pushed 0.3 m sideways halfway along a 10 m leg (as a bump might), the robot steers back
  // onto the leg -- the line the planner checked -- well before the waypoint, instead of
  // driving the straight line from where it was pushed to the waypoint.
  const DriveLimits l = amigobot_limits();
  const std::vector<Vec> path{{1.0, 0.0}, {11.0, 0.0}};
  bool kicked = false;
  const Drive d = drive(path, {0.0, 0.0, 0.0}, l, [&](Pose2d& p, int) {
    if (!kicked && p.x_m > 5.0) {
      p.y_m += 0.3;
      kicked = true;
    }
  });
  ASSERT_TRUE(kicked);
  ASSERT_TRUE(d.done);
  for (const Pose2d& p : d.poses) {
    if (p.x_m > 8.0) {
      EXPECT_LT(std::abs(p.y_m), 0.05) << p.x_m;
    }
    EXPECT_LT(p.y_m, 0.3 + kTolerance);  // no overshoot away from the leg
  }
}

/// A 90-degree left turn at (10, 0) toward (10, 10), its corner rounded into an arc of
/// `radius_m` drawn as chords of about 15 degrees (as the robot's planner draws them).
std::vector<Vec> rounded_l(double radius_m) {
  std::vector<Vec> path;
  const int n = 6;
  for (int k = 0; k <= n; ++k) {
    const double phi = 0.5 * M_PI * k / n;
    path.emplace_back(10.0 - radius_m + radius_m * std::sin(phi), radius_m - radius_m * std::cos(phi));
  }
  path.emplace_back(10.0, 10.0);
  return path;
}

/// Distance from p to the polyline start -> path.
double polyline_distance(const Vec& p, const Vec& start, const std::vector<Vec>& path) {
  double best = segment_distance(p, start, path.front());
  for (std::size_t j = 0; j + 1 < path.size(); ++j) best = std::min(best, segment_distance(p, path[j], path[j + 1]));
  return best;
}

TEST(WorldFollower, ARoundedCornerIsTakenFasterThanTheSharpOneAndWithinTheTolerance) {
  // The chords of an arc are points of a curve, not corners: the robot does not brake to a
  // corner's speed for each, so the rounded L takes less (simulated) time than the sharp
  // one, and it stays within its tolerance of the chords -- the room the planner kept for
  // it beyond the body -- within the limits, and without stopping.
  const DriveLimits l = amigobot_limits();
  const Drive sharp = drive({{10.0, 0.0}, {10.0, 10.0}}, {0.0, 0.0, 0.0}, l);
  ASSERT_TRUE(sharp.done);
  const std::vector<Vec> path = rounded_l(0.6);
  const Drive d = drive(path, {0.0, 0.0, 0.0}, l);
  ASSERT_TRUE(d.done);
  EXPECT_LT(d.poses.size(), sharp.poses.size());
  expect_within_limits(d, l);
  bool underway = false;
  double slowest_on_arc = l.max_speed_mps;
  for (std::size_t k = 0; k < d.poses.size(); ++k) {
    const Twist& v = d.velocities[k];
    const Vec p = d.poses[k].position();
    EXPECT_LE(polyline_distance(p, {0.0, 0.0}, path), kTolerance) << k;
    underway = underway || v.v_mps > 0.3;
    if (underway && (p - path.back()).norm() > 0.5) {
      EXPECT_GT(v.v_mps, 0.05) << "stopped at tick " << k;
    }
    if (p.x() > path.front().x() && p.y() < path[path.size() - 2].y()) slowest_on_arc = std::min(slowest_on_arc, v.v_mps);
  }
  // The sharp corner's speed is ~0.1 m/s; on the arc the turn-rate limit on its radius binds.
  EXPECT_GT(slowest_on_arc, 0.5 * WaypointFollower::kCurveTurnShare * l.max_turn_rate_radps * 0.6);
}

TEST(WorldFollower, APointOfACurvePassedWideIsNotTurnedBackFor) {
  // Pushed off a curve (as a bump might), the robot may pass a chord point farther than its
  // tolerance: it counts it as passed instead of turning back for it, and drives on to the
  // end without stopping.
  const DriveLimits l = amigobot_limits();
  const std::vector<Vec> path = rounded_l(0.9);
  bool kicked = false;
  const Drive d = drive(path, {0.0, 0.0, 0.0}, l, [&](Pose2d& p, int) {
    if (!kicked && p.x_m > path[2].x()) {
      const Vec centre(10.0 - 0.9, 0.9);  // 0.25 m inward, toward the curve's centre
      const Vec inward = (centre - p.position()).normalized();
      p.x_m += 0.25 * inward.x();
      p.y_m += 0.25 * inward.y();
      kicked = true;
    }
  });
  ASSERT_TRUE(kicked);
  ASSERT_TRUE(d.done);
  EXPECT_GT(*std::max_element(d.closest_m.begin(), d.closest_m.end()), kTolerance);  // one was passed wide
  bool underway = false;
  for (std::size_t k = 0; k < d.poses.size(); ++k) {
    underway = underway || d.velocities[k].v_mps > 0.3;
    if (underway && (d.poses[k].position() - path.back()).norm() > 0.5) {
      EXPECT_GT(d.velocities[k].v_mps, 0.05) << "stopped at tick " << k;
    }
  }
}

TEST(WorldFollower, InTheWorldAnLPathIsDrivenWithoutStopping) {
  // The same through World::set_waypoints: the body's limits hold every tick, it does not
  // stop at the corner, and it ends on the last waypoint.
  auto w = test::make_world(test::box_grid(240, 240));
  const RobotTypeConfig type = amigobot();
  ASSERT_TRUE(w->add_robot(1, type, {1.0, 1.0, 0.0}));
  const std::vector<Vec> path{{9.0, 1.0}, {9.0, 9.0}};
  ASSERT_TRUE(w->set_waypoints(1, path));
  Twist prev{};
  bool underway = false;
  for (int k = 0; k < 600 && !w->robot(1)->waypoints_done; ++k) {
    w->step();
    const auto s = *w->robot(1);
    EXPECT_FALSE(s.bumped);
    EXPECT_LE(std::abs(s.velocity.v_mps), type.max_speed_mps + 1e-9);
    EXPECT_LE(std::abs(s.velocity.w_radps), type.max_turn_rate_radps + 1e-9);
    EXPECT_LE(std::abs(s.velocity.v_mps - prev.v_mps), type.max_accel_mps2 * w->dt_s() + 1e-9);
    EXPECT_LE(std::abs(s.velocity.w_radps - prev.w_radps),
              type.max_angular_accel_radps2 * w->dt_s() + 1e-9);
    prev = s.velocity;
    underway = underway || s.velocity.v_mps > 0.3;
    if (underway && !s.waypoints_done && (s.pose.position() - path.back()).norm() > 0.5) {
      EXPECT_GT(s.velocity.v_mps, 0.05) << "stopped at t = " << w->time_s();
    }
  }
  const auto s = *w->robot(1);
  EXPECT_TRUE(s.waypoints_done);
  EXPECT_LE((s.pose.position() - path.back()).norm(), type.waypoint_tolerance_m + 1e-9);
}

}  // namespace
}  // namespace centibots::world
