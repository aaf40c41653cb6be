#include "centibots/mapping/log_odds_map.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "centibots/mapping/ray_trace.hpp"

namespace centibots::mapping {

std::string MappingError::to_string() const {
  return file.empty() ? message : file + ": " + message;
}

std::vector<std::uint16_t> ranges_to_mm(const std::vector<float>& ranges_m) {
  std::vector<std::uint16_t> out;
  out.reserve(ranges_m.size());
  for (float r : ranges_m) {
    const double mm = std::clamp(std::round(static_cast<double>(r) * 1000.0), 0.0, 65535.0);
    out.push_back(static_cast<std::uint16_t>(mm));
  }
  return out;
}

LogOddsMap::LogOddsMap(int width, int height, double resolution_m, Eigen::Vector2d origin_m,
                       LogOddsParams params)
    : geometry_(width, height, resolution_m, origin_m),
      params_(params),
      cells_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f),
      stood_on_(cells_.size(), 0) {
  // geometry_ carries the frame only; the log-odds are the state, so drop its cell buffer.
  geometry_.data().clear();
  geometry_.data().shrink_to_fit();
}

void LogOddsMap::update(std::size_t index, float delta) {
  cells_[index] = std::clamp(cells_[index] + delta, params_.clamp_min, params_.clamp_max);
}

Expected<FuseResult, MappingError> LogOddsMap::fuse(const ScanMessage& scan) {
  return fuse_at(scan, scan.x_m, scan.y_m, scan.yaw_rad);
}

Expected<FuseResult, MappingError> LogOddsMap::fuse_at(const ScanMessage& scan, double x_m,
                                                       double y_m, double yaw_rad) {
  if (scan.ranges_mm.empty() || !(scan.max_range_m > 0.0) ||
      !std::isfinite(scan.angle_increment_rad) || !std::isfinite(x_m) || !std::isfinite(y_m)) {
    return unexpected(MappingError{MappingError::Kind::kBadScan, "",
                                   "scan of robot " + std::to_string(scan.robot) + " seq " +
                                       std::to_string(scan.sequence) +
                                       ": needs beams, max_range_m > 0 and a finite pose"});
  }
  if (has_fused(scan.id())) return FuseResult::kDuplicate;
  const Eigen::Vector2d origin(x_m, y_m);
  const double usable_m = std::min(params_.usable_range_m, scan.max_range_m);
  for (std::size_t i = 0; i < scan.ranges_mm.size(); ++i) {
    if (scan.ranges_mm[i] == ScanMessage::kNoReadingMm) continue;
    const double range_m = scan.ranges_mm[i] / 1000.0;
    const double angle = yaw_rad + scan.angle_min_rad + static_cast<double>(i) *
                                                             scan.angle_increment_rad;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    // A beam at max range saw nothing: only its misses count.
    const bool hit = range_m < scan.max_range_m - 1e-3 && range_m <= usable_m;
    const double miss_to_m =
        hit ? std::max(0.0, range_m - params_.range_margin_m) : std::min(range_m, usable_m);
    trace_ray(geometry_, origin, dir, miss_to_m,
              [&](CellIndex c) { update(geometry_.index(c), params_.miss); });
    if (hit) {
      const CellIndex end = geometry_.cell_at(origin + dir * (range_m + params_.range_margin_m));
      if (geometry_.in_bounds(end)) {
        // Undo a miss the same beam may have put on its own end cell.
        const CellIndex before = geometry_.cell_at(origin + dir * miss_to_m);
        if (before == end) update(geometry_.index(end), -params_.miss);
        update(geometry_.index(end), params_.hit);
      }
    }
  }
  fused_.insert(scan.id());
  return FuseResult::kFused;
}

OccupancyGrid LogOddsMap::to_grid() const {
  OccupancyGrid out(geometry_.width(), geometry_.height(), geometry_.resolution_m(),
                    geometry_.origin_m());
  auto& data = out.data();
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const float l = cells_[i];
    data[i] = stood_on_[i] != 0               ? OccupancyGrid::kFree
              : l > params_.occupied_threshold  ? OccupancyGrid::kOccupied
              : l < params_.free_threshold    ? OccupancyGrid::kFree
                                              : OccupancyGrid::kUnknown;
  }
  return out;
}

std::size_t LogOddsMap::mark_stood_on(const Eigen::Vector2d& center_m, double radius_m) {
  if (!(radius_m > 0.0)) return 0;
  const double res = geometry_.resolution_m();
  const CellIndex lo = geometry_.cell_at(center_m - Eigen::Vector2d(radius_m, radius_m));
  const CellIndex hi = geometry_.cell_at(center_m + Eigen::Vector2d(radius_m, radius_m));
  std::size_t marked = 0;
  for (int y = std::max(lo.y, 0); y <= std::min(hi.y, geometry_.height() - 1); ++y) {
    for (int x = std::max(lo.x, 0); x <= std::min(hi.x, geometry_.width() - 1); ++x) {
      const Eigen::Vector2d c = geometry_.origin_m() + Eigen::Vector2d((x + 0.5) * res, (y + 0.5) * res);
      if ((c - center_m).norm() >= radius_m) continue;  // strict: see the header
      auto& flag = stood_on_[geometry_.index({x, y})];
      if (flag == 0) ++marked;
      flag = 1;
    }
  }
  return marked;
}

std::size_t LogOddsMap::fused_count_of(std::uint32_t robot) const {
  const auto lo = fused_.lower_bound(ScanId{robot, 0});
  const auto hi = robot == UINT32_MAX ? fused_.end() : fused_.lower_bound(ScanId{robot + 1, 0});
  return static_cast<std::size_t>(std::distance(lo, hi));
}

std::vector<std::uint32_t> LogOddsMap::fused_robots() const {
  std::vector<std::uint32_t> out;
  for (auto it = fused_.begin(); it != fused_.end();) {
    out.push_back(it->robot);
    if (it->robot == UINT32_MAX) break;
    it = fused_.lower_bound(ScanId{it->robot + 1, 0});
  }
  return out;
}

}  // namespace centibots::mapping
