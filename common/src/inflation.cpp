#include "centibots/common/inflation.hpp"

#include "centibots/common/distance_transform.hpp"

namespace centibots {

std::vector<float> obstacle_distance_m(const OccupancyGrid& grid, const InflationOptions& options) {
  const auto& data = grid.data();
  std::vector<std::uint8_t> obstacle(data.size(), 0);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::int8_t v = data[i];
    obstacle[i] = (v >= options.occupied_min_value || (v < 0 && options.unknown_is_obstacle)) ? 1 : 0;
  }
  std::vector<float> out = euclidean_distance_transform(grid.width(), grid.height(), obstacle);
  const auto res = static_cast<float>(grid.resolution_m());
  for (float& d : out) d *= res;  // infinity (no obstacle at all) stays infinity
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
