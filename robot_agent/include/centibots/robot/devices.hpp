#pragma once
// The devices a robot brain sees (STYLE.md, argos3's control interface): a Drive, the body's
// proprioception (odometry, battery, bumper) and a Camera. sim_world implements them in the
// twin and the process; a real robot could too. The radio is common/radio.hpp's Radio.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace centibots::robot {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  [[nodiscard]] Eigen::Vector2d position() const { return {x_m, y_m}; }
};

/// What the body reports each tick.
struct BodyState {
  Pose2 odometry_pose;         ///< what the robot believes (dead reckoning)
  double battery_level = 1.0;  ///< charge in [0, 1]
  bool bumped = false;         ///< the last tick's motion was cut short
  bool waypoints_done = true;  ///< following nothing, or reached the last waypoint
};

struct Sighting {
  std::uint32_t target = 0;
  bool is_ooi = false;
  double bearing_rad = 0.0;  ///< relative to the heading, counter-clockwise
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

class Drive {
 public:
  virtual ~Drive() = default;
  /// Follows the waypoints in order (the body's own controller), replacing any command.
  virtual void follow(const std::vector<Eigen::Vector2d>& waypoints_m) = 0;
  /// Body-frame velocity, replacing any command.
  virtual void velocity(double v_mps, double w_radps) = 0;
  virtual void stop() = 0;
};

class Body {
 public:
  virtual ~Body() = default;
  [[nodiscard]] virtual BodyState state() const = 0;
  /// The latest camera frame's detections (empty without a camera or before the first frame).
  [[nodiscard]] virtual std::vector<Sighting> camera() const = 0;
};

}  // namespace centibots::robot
