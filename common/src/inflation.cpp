#include "centibots/common/inflation.hpp"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace centibots {

std::vector<float> obstacle_distance_m(const OccupancyGrid& grid, const InflationOptions& options) {
  const int w = grid.width();
  const int h = grid.height();
  std::vector<float> out(grid.cell_count(), 0.0F);
  if (w == 0 || h == 0) return out;
  // distanceTransform measures the distance to the nearest zero pixel: obstacles are 0.
  cv::Mat src(h, w, CV_8UC1);
  const auto& data = grid.data();
  bool any_obstacle = false;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::int8_t v = data[i];
    const bool obstacle = v >= options.occupied_min_value || (v < 0 && options.unknown_is_obstacle);
    any_obstacle = any_obstacle || obstacle;
    src.data[i] = obstacle ? 0 : 255;
  }
  if (!any_obstacle) {
    std::fill(out.begin(), out.end(), std::numeric_limits<float>::infinity());
    return out;
  }
  cv::Mat dist(h, w, CV_32FC1, out.data());
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const auto res = static_cast<float>(grid.resolution_m());
  for (float& d : out) d *= res;
  return out;
}

OccupancyGrid inflate_obstacles(const OccupancyGrid& grid, double radius_m,
                                const InflationOptions& options) {
  OccupancyGrid out = grid;
  if (radius_m <= 0.0) return out;
  const std::vector<float> dist = obstacle_distance_m(grid, options);
  // A small tolerance so that a radius of exactly k cells includes the k-th ring.
  const double limit = radius_m + 1e-6;
  auto& data = out.data();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i] >= 0 && data[i] < options.occupied_min_value && dist[i] <= limit) {
      data[i] = OccupancyGrid::kOccupied;
    }
  }
  return out;
}

}  // namespace centibots
