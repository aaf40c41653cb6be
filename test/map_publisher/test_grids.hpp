#pragma once
// Planning maps shared by the mapper tests.
#include "centibots/common/occupancy_grid.hpp"

namespace centibots::mapping::testing {

/// A corridor along x at 0.1 m, free from x = 2 m to 8 m (1.2 m wide, walled) and unknown
/// beyond both ends: two frontiers the laser never resolves.
inline OccupancyGrid corridor() {
  OccupancyGrid g(100, 14, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int x = 1; x < 99; ++x)
    for (int y = 1; y < 13; ++y)
      g.set({x, y}, x >= 20 && x < 80 ? OccupancyGrid::kFree : OccupancyGrid::kUnknown);
  return g;
}

}  // namespace centibots::mapping::testing
