#include "centibots/world/sensors.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

namespace centibots::world {

LaserScan simulate_laser(const WallMap& walls, const Pose2d& pose, const LaserConfig& c, Rng& rng,
                         double stamp_s) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.pose = pose;
  scan.max_range_m = c.max_range_m;
  // A full circle does not repeat its first beam; a partial fan spans both ends.
  const bool full_circle = c.fov_rad >= 2.0 * M_PI - 1e-9;
  scan.angle_min_rad = full_circle ? -M_PI : -0.5 * c.fov_rad;
  const int n = c.beam_count;
  scan.angle_increment_rad = n > 1 ? c.fov_rad / (full_circle ? n : n - 1) : 0.0;
  scan.ranges_m.resize(static_cast<std::size_t>(n));
  std::normal_distribution<double> noise(0.0, c.range_noise_sigma_m);
  const Eigen::Vector2d origin = pose.position();
  // Beam directions by rotating the first one (one sin/cos pair per scan, not per beam);
  // re-anchored every 32 beams so rounding cannot accumulate.
  const Eigen::Rotation2Dd step(scan.angle_increment_rad);
  Eigen::Vector2d dir;
  for (int i = 0; i < n; ++i) {
    if (i % 32 == 0) {
      const double a = pose.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
      dir = {std::cos(a), std::sin(a)};
    } else {
      dir = step * dir;
    }
    double r = walls.cast_ray(origin, dir, c.max_range_m);
    if (r < c.max_range_m && c.range_noise_sigma_m > 0.0) {
      r = std::clamp(r + noise(rng), 0.0, c.max_range_m);
    }
    scan.ranges_m[static_cast<std::size_t>(i)] = static_cast<float>(r);
  }
  return scan;
}

std::vector<Detection> simulate_camera(const WallMap& walls, const Pose2d& pose,
                                       const CameraConfig& c, std::span<const Target> targets) {
  std::vector<Detection> out;
  const Eigen::Vector2d eye = pose.position();
  for (const Target& t : targets) {
    const Eigen::Vector2d to = t.position_m - eye;
    const double range = to.norm();
    if (range > c.max_range_m) continue;
    const double bearing =
        range > 0.0 ? wrap_angle(std::atan2(to.y(), to.x()) - pose.yaw_rad) : 0.0;
    if (std::abs(bearing) > 0.5 * c.fov_rad) continue;
    if (!walls.line_of_sight(eye, t.position_m)) continue;
    out.push_back({t.id, t.is_ooi, range, bearing, t.position_m});
  }
  return out;
}

void Odometry::update(const Pose2d& before, const Pose2d& after, const OdometryConfig& c,
                      Rng* rng) {
  const Eigen::Vector2d delta = after.position() - before.position();
  double d = delta.norm();
  if (!noisy(c) || rng == nullptr) {
    // Exact odometry started at the true pose stays the true pose.
    pose_ = after;
    distance_m_ += d;
    return;
  }
  double dyaw = wrap_angle(after.yaw_rad - before.yaw_rad);
  // Direction of travel relative to the heading (pi when reversing).
  const double along =
      d > 1e-12 ? wrap_angle(std::atan2(delta.y(), delta.x()) - before.yaw_rad) : 0.0;
  if (c.distance_sigma_per_m > 0.0 && d > 0.0) {
    d += std::normal_distribution<double>(0.0, c.distance_sigma_per_m * d)(*rng);
  }
  if (c.yaw_sigma_per_rad > 0.0 && dyaw != 0.0) {
    dyaw += std::normal_distribution<double>(0.0, c.yaw_sigma_per_rad * std::abs(dyaw))(*rng);
  }
  const double heading = pose_.yaw_rad + along;
  pose_.x_m += d * std::cos(heading);
  pose_.y_m += d * std::sin(heading);
  pose_.yaw_rad = wrap_angle(pose_.yaw_rad + dyaw);
  distance_m_ += std::abs(d);
}

}  // namespace centibots::world
