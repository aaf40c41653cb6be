#pragma once
// A robot body inside the World (private to the library's sources).
#include <memory>
#include <optional>

#include "centibots/world/battery.hpp"
#include "centibots/world/kinematics.hpp"
#include "centibots/world/world.hpp"

namespace centibots::world {

struct World::Body {
  Body(RobotId id_in, const RobotTypeConfig& type_in, const Pose2d& pose_in, std::uint64_t seed)
      : id(id_in),
        type(type_in),
        limits{type_in.max_speed_mps, type_in.max_accel_mps2, type_in.max_turn_rate_radps,
               type_in.max_angular_accel_radps2},
        pose(pose_in),
        heading(heading_of(pose_in)),
        battery(type_in.battery),
        odometry(pose_in),
        seed_(seed) {}

  /// Streams are created on first use (an mt19937_64 is 2.5 kB; most robots need none),
  /// seeded by (master seed, stream, robot id), so when they are created does not matter.
  Rng& odometry_rng() { return lazy(odometry_rng_, "world.odometry"); }
  Rng& laser_rng() { return lazy(laser_rng_, "world.laser"); }

  enum class Mode { kVelocity, kWaypoints };

  RobotId id;
  RobotTypeConfig type;
  DriveLimits limits;
  Pose2d pose;
  /// heading_of(pose), turned along with the pose each step (see integrate_pose) and
  /// recomputed every kHeadingAnchorSteps steps so rounding cannot build up.
  Eigen::Vector2d heading;
  static constexpr int kHeadingAnchorSteps = 256;
  int heading_steps = 0;
  Twist velocity;
  Mode mode = Mode::kVelocity;
  Twist command;
  WaypointFollower follower;
  Battery battery;
  Odometry odometry;
  int radio_index = -1;
  bool alive = true;
  bool bumped = false;
  bool bumped_wall = false;
  std::optional<RobotId> bumped_robot;
  /// Last wall cell / body index this robot ran into: tried first, so a robot pressed
  /// against an obstacle is rejected in one test (blocked() is true out of bounds).
  CellIndex wall_hint{-1, -1};
  std::size_t robot_hint = World::kNoBody;
  std::uint64_t radio_bytes_seen = 0;
  double next_laser_s = 0.0;
  double next_camera_s = 0.0;
  std::optional<LaserScan> laser;
  std::optional<CameraFrame> camera;

 private:
  Rng& lazy(std::unique_ptr<Rng>& rng, const char* stream) {
    if (!rng) rng = std::make_unique<Rng>(make_rng(seed_, stream, id));
    return *rng;
  }
  std::uint64_t seed_;
  std::unique_ptr<Rng> odometry_rng_;
  std::unique_ptr<Rng> laser_rng_;
};

}  // namespace centibots::world
