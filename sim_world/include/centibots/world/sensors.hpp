#pragma once
// Simulated devices: laser (ray casting on the true grid), camera (targets in range and field
// of view with line of sight), odometry (integrated true motion, optionally noisy).
// Bumpers are a by-product of motion (see RobotState::bumped).
#include <Eigen/Core>
#include <span>
#include <vector>

#include "centibots/common/rng.hpp"
#include "centibots/world/robot_type.hpp"
#include "centibots/world/types.hpp"
#include "centibots/world/wall_map.hpp"

namespace centibots::world {

/// One laser sweep, laid out like sensor_msgs/LaserScan: beam i looks at
/// yaw + angle_min_rad + i * angle_increment_rad. A beam with no return reads max_range_m.
struct LaserScan {
  double stamp_s = 0.0;
  Pose2d pose;  ///< true pose of the sensor when the scan was taken
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double max_range_m = 0.0;
  std::vector<float> ranges_m;
};

/// Something solid besides the walls that a laser beam stops at: another robot's body.
struct LaserDisc {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

/// Distance along the unit direction `dir` from `origin_m` to where the ray enters the disc;
/// 0 when the origin is inside it, +inf when the ray misses.
double ray_disc(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& dir, const LaserDisc& disc);

/// Casts every beam against the true grid and against `discs` (the other robots near the
/// sensor; a real laser returns their bodies, not the wall behind them). Each beam reads the
/// nearest hit, then the range noise.
LaserScan simulate_laser(const WallMap& walls, const Pose2d& pose, const LaserConfig& config,
                         Rng& rng, double stamp_s, std::span<const LaserDisc> discs = {});

/// Something a camera can see: the OOI or an intruder.
struct Target {
  TargetId id = 0;
  bool is_ooi = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

struct Detection {
  TargetId target = 0;
  bool is_ooi = false;
  double range_m = 0.0;
  double bearing_rad = 0.0;  ///< relative to the robot's heading, counter-clockwise
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

/// Targets within range, inside the field of view and in line of sight on the grid.
std::vector<Detection> simulate_camera(const WallMap& walls, const Pose2d& pose,
                                       const CameraConfig& config, std::span<const Target> targets);

/// Dead reckoning from the true motion of each tick, with errors proportional to the motion.
class Odometry {
 public:
  explicit Odometry(const Pose2d& start) : pose_(start) {}
  /// `rng` may be null when the config has no noise (the estimate then equals the truth).
  void update(const Pose2d& before, const Pose2d& after, const OdometryConfig& config, Rng* rng);
  [[nodiscard]] static bool noisy(const OdometryConfig& c) {
    return c.distance_sigma_per_m > 0.0 || c.yaw_sigma_per_rad > 0.0;
  }
  [[nodiscard]] const Pose2d& pose() const { return pose_; }
  [[nodiscard]] double distance_m() const { return distance_m_; }

 private:
  Pose2d pose_;
  double distance_m_ = 0.0;
};

}  // namespace centibots::world
