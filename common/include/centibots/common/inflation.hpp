#pragma once
// Obstacle inflation by a robot radius: every cell whose centre lies within `radius_m` of an
// obstacle cell's centre becomes occupied, so a point robot planning on the result keeps the
// real robot's body clear of walls. Unknown is never made free.
#include "centibots/common/occupancy_grid.hpp"

namespace centibots {

struct InflationOptions {
  /// inflate around unknown cells too (safe default: an unmapped area may be a wall)
  bool unknown_is_obstacle = true;
  /// cells with value >= this count as obstacles (map_server's 65 % occupied threshold)
  int occupied_min_value = 50;
};

/// A copy of `grid` with obstacles grown by `radius_m` (exact Euclidean distance, linear
/// time: distance_transform.hpp). Unknown cells stay unknown.
OccupancyGrid inflate_obstacles(const OccupancyGrid& grid, double radius_m,
                                const InflationOptions& options = {});

/// Euclidean distance in metres from each cell centre to the nearest obstacle cell centre
/// (0 on obstacles), row-major like the grid's data.
std::vector<float> obstacle_distance_m(const OccupancyGrid& grid,
                                       const InflationOptions& options = {});

}  // namespace centibots
