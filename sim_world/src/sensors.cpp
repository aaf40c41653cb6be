#include "centibots/world/sensors.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace centibots::world {

double ray_disc(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& dir, const LaserDisc& disc) {
  // |o + t d - c| = r with |d| = 1: t^2 + 2 b t + k = 0, b = (o - c).d, k = |o - c|^2 - r^2.
  const Eigen::Vector2d m = origin_m - disc.center_m;
  const double k = m.squaredNorm() - disc.radius_m * disc.radius_m;
  if (k <= 0.0) return 0.0;
  const double b = m.dot(dir);
  const double disc_q = b * b - k;
  if (b >= 0.0 || disc_q < 0.0) return std::numeric_limits<double>::infinity();
  return -b - std::sqrt(disc_q);
}

namespace {

/// Lowers the ranges of the beams that can hit `disc`, whose centre is `to` from the origin
/// at distance `dist`. Only the beams inside the disc's angular extent (bearing +- asin(r /
/// d), one beam of margin each side) are tested, so a robot costs a few beams, not the whole
/// sweep. Testing a beam that misses changes nothing (ray_disc is exact), so the extent only
/// has to cover the beams that can hit.
void cast_disc(const LaserDisc& disc, const Eigen::Vector2d& origin, const Eigen::Vector2d& to,
               double dist, double first_beam_rad, double increment_rad, bool full_circle,
               const std::vector<Eigen::Vector2d>& dirs, std::vector<double>& range) {
  const int n = static_cast<int>(range.size());
  const auto test = [&](int j) {
    const auto u = static_cast<std::size_t>(j);
    range[u] = std::min(range[u], ray_disc(origin, dirs[u], disc));
  };
  if (dist <= disc.radius_m || increment_rad <= 0.0) {
    for (int j = 0; j < n; ++j) test(j);
    return;
  }
  const double half = std::asin(disc.radius_m / dist);
  double rel = std::atan2(to.y(), to.x()) - first_beam_rad;
  rel -= 2.0 * M_PI * std::floor(rel / (2.0 * M_PI));  // in [0, 2 pi)
  // A partial fan can meet the disc's extent across the wrap, on either side.
  for (const double centre : {rel, rel - 2.0 * M_PI, rel + 2.0 * M_PI}) {
    const int lo = static_cast<int>(std::floor((centre - half) / increment_rad)) - 1;
    const int hi = static_cast<int>(std::ceil((centre + half) / increment_rad)) + 1;
    if (full_circle) {
      for (int i = lo; i <= hi; ++i) test(((i % n) + n) % n);
      break;  // the modulo already covers the wrap
    }
    for (int i = std::max(lo, 0); i <= std::min(hi, n - 1); ++i) test(i);
  }
}

}  // namespace

LaserScan simulate_laser(const WallMap& walls, const Pose2d& pose, const LaserConfig& c, Rng& rng,
                         double stamp_s, std::span<const LaserDisc> discs) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.pose = pose;
  scan.max_range_m = c.max_range_m;
  // A full circle does not repeat its first beam; a partial fan spans both ends.
  const bool full_circle = c.fov_rad >= 2.0 * M_PI - 1e-9;
  scan.angle_min_rad = full_circle ? -M_PI : -0.5 * c.fov_rad;
  const int n = c.beam_count;
  scan.angle_increment_rad = n > 1 ? c.fov_rad / (full_circle ? n : n - 1) : 0.0;
  const auto un = static_cast<std::size_t>(n);
  scan.ranges_m.resize(un);
  const Eigen::Vector2d origin = pose.position();
  // Beam directions by rotating the first one (one sin/cos pair per scan, not per beam);
  // re-anchored every 32 beams so rounding cannot accumulate.
  // As a matrix: Rotation2D's own product takes a sin/cos pair on every use.
  const Eigen::Matrix2d step = Eigen::Rotation2Dd(scan.angle_increment_rad).toRotationMatrix();
  std::vector<Eigen::Vector2d> dirs(un);
  std::vector<double> range(un);
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (i % 32 == 0) {
      const double a = pose.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
      dirs[u] = {std::cos(a), std::sin(a)};
    } else {
      dirs[u] = step * dirs[u - 1];
    }
  }
  walls.cast_rays(origin, dirs, c.max_range_m, range);
  // A fan no wider than a half-turn (the LMS200's) sees nothing behind the line through the
  // sensor square to its heading: such discs are skipped before any trigonometry. The
  // margin dwarfs the beams' rounding (~1e-15 rad over at most max_range_m).
  const bool half_plane = c.fov_rad <= M_PI;
  const Eigen::Vector2d facing(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  constexpr double kBehindMarginM = 1e-9;
  for (const LaserDisc& d : discs) {
    const Eigen::Vector2d to = d.center_m - origin;
    if (half_plane && to.dot(facing) + d.radius_m < -kBehindMarginM) continue;
    const double dist = to.norm();
    if (dist - d.radius_m >= c.max_range_m) continue;
    cast_disc(d, origin, to, dist, pose.yaw_rad + scan.angle_min_rad, scan.angle_increment_rad,
              full_circle, dirs, range);
  }
  std::normal_distribution<double> noise(0.0, c.range_noise_sigma_m);
  for (std::size_t u = 0; u < un; ++u) {
    double r = std::min(range[u], c.max_range_m);
    if (r < c.max_range_m && c.range_noise_sigma_m > 0.0) {
      r = std::clamp(r + noise(rng), 0.0, c.max_range_m);
    }
    scan.ranges_m[u] = static_cast<float>(r);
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
