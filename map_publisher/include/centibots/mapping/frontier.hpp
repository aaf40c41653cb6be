#pragma once
// Frontiers (Yamauchi 1997): free cells with an unknown 4-neighbour, grouped into 8-connected
// clusters. Exploration drives to them because that is where the map can still grow.
#include <Eigen/Core>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::mapping {

struct Frontier {
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  /// the frontier cell nearest the centroid: a free cell a robot can be sent to
  CellIndex goal_cell;
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  /// number of frontier cells
  int size = 0;
  std::vector<CellIndex> cells;
};

/// Clusters of at least `min_size` frontier cells, in scan order of their first cell.
std::vector<Frontier> find_frontiers(const OccupancyGrid& grid, int min_size = 1);

/// A coarser copy of `grid` for planning: a coarse cell is occupied when any of its
/// factor x factor cells is, else free when more of them are free than unknown, else
/// unknown. factor 1 returns a copy.
OccupancyGrid downsample(const OccupancyGrid& grid, int factor);

}  // namespace centibots::mapping
