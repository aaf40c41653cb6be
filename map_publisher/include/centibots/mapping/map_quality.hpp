#pragma once
// Map quality against the ground truth (issue 6): how much of the free space a robot could
// reach was mapped, and how many mapped cells say the wrong thing.
#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"

namespace centibots::mapping {

struct MapQuality {
  /// reachable truth-free cells that the map calls free / reachable truth-free cells
  double mapped_fraction = 0.0;
  /// known map cells whose class (free/occupied) contradicts the truth / known map cells;
  /// truth cells that are not free (walls, unknown) count as occupied, as in sim_world
  double wrong_fraction = 0.0;
  std::size_t reachable_free_cells = 0;
  std::size_t mapped_free_cells = 0;
  std::size_t known_cells = 0;
  std::size_t wrong_cells = 0;
};

/// Compared on the truth's cells (each looks up the map cell under its centre).
/// "Reachable" = 4-connected to `start_m` through truth-free cells. Error when the start is
/// not on a free truth cell.
Expected<MapQuality, std::string> evaluate_map(const OccupancyGrid& map, const OccupancyGrid& truth,
                                               const Eigen::Vector2d& start_m);

}  // namespace centibots::mapping
