#include "centibots/mapping/teammate_mask.hpp"

#include <algorithm>
#include <cmath>

namespace centibots::mapping {

std::size_t mask_teammates(std::vector<float>& ranges_m, const Eigen::Vector2d& sensor_m,
                           double yaw_rad, double angle_min_rad, double angle_increment_rad,
                           std::span<const TeammateDisc> teammates) {
  std::size_t masked = 0;
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    const double a = yaw_rad + angle_min_rad + static_cast<double>(i) * angle_increment_rad;
    const Eigen::Vector2d end =
        sensor_m + static_cast<double>(ranges_m[i]) * Eigen::Vector2d(std::cos(a), std::sin(a));
    for (const TeammateDisc& t : teammates) {
      if ((end - t.centre_m).squaredNorm() <= t.radius_m * t.radius_m) {
        ranges_m[i] = 0.0f;
        ++masked;
        break;
      }
    }
  }
  return masked;
}

std::size_t mask_teammates(std::vector<float>& ranges_m, const Eigen::Vector2d& sensor_m,
                           double yaw_rad, double angle_min_rad, double angle_increment_rad,
                           std::span<const Eigen::Vector2d> teammates_m, double radius_m) {
  std::vector<TeammateDisc> discs;
  discs.reserve(teammates_m.size());
  for (const Eigen::Vector2d& t : teammates_m) discs.push_back({t, radius_m});
  return mask_teammates(ranges_m, sensor_m, yaw_rad, angle_min_rad, angle_increment_rad, discs);
}

void TeammatePoses::heard(std::uint32_t robot, const Eigen::Vector2d& at_m, double stamp_s,
                          double heard_s) {
  auto it = last_.find(robot);
  if (it != last_.end() && it->second.stamp_s >= stamp_s) return;
  last_[robot] = {at_m, stamp_s, std::max(0.0, heard_s - stamp_s)};
}

std::vector<TeammateDisc> TeammatePoses::discs(double now_s) const {
  std::vector<TeammateDisc> out;
  for (const auto& [robot, h] : last_) {
    const double age_s = std::max(0.0, now_s - h.stamp_s);
    if (age_s > params_.max_age_s) continue;
    const double moved_m = std::min(params_.max_speed_mps * age_s,
                                    params_.keyframe_travel_m + params_.max_speed_mps * h.latency_s);
    out.push_back({h.at_m, params_.body_radius_m + params_.margin_m + moved_m});
  }
  return out;
}

}  // namespace centibots::mapping
