#include "centibots/mapping/teammate_mask.hpp"

#include <cmath>

namespace centibots::mapping {

std::size_t mask_teammates(std::vector<float>& ranges_m, const Eigen::Vector2d& sensor_m,
                           double yaw_rad, double angle_min_rad, double angle_increment_rad,
                           std::span<const Eigen::Vector2d> teammates_m, double radius_m) {
  std::size_t masked = 0;
  const double r2 = radius_m * radius_m;
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    const double a = yaw_rad + angle_min_rad + static_cast<double>(i) * angle_increment_rad;
    const Eigen::Vector2d end =
        sensor_m + static_cast<double>(ranges_m[i]) * Eigen::Vector2d(std::cos(a), std::sin(a));
    for (const Eigen::Vector2d& t : teammates_m) {
      if ((end - t).squaredNorm() <= r2) {
        ranges_m[i] = 0.0f;
        ++masked;
        break;
      }
    }
  }
  return masked;
}

}  // namespace centibots::mapping
