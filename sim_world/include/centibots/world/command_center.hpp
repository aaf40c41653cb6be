#pragma once
// Where the command center stands when the config does not say: the most open point of the
// building (largest clearance; the first such cell in row order), so that a crowd of robots
// has room to start. Deterministic: sim_world, the commander, the dispatchers and the robots
// all find the same point on the same map.
#include <Eigen/Core>
#include <optional>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::world {

class WallMap;

/// nullopt when the map has no free cell.
std::optional<Eigen::Vector2d> most_open_point(const WallMap& walls);
std::optional<Eigen::Vector2d> most_open_point(const OccupancyGrid& grid);

}  // namespace centibots::world
