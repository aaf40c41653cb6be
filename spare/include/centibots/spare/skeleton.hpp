#pragma once
// The skeleton of free space: a Voronoi diagram computed by wavefront expansion on the grid
// (paper, section 3.1, after Barraquand & Latombe [2]). Every boundary obstacle cell is a
// site; a bucketed wavefront carries each site outward, so every free cell learns its nearest
// site and its clearance in one pass over the free cells (linear in their number). Cells where
// waves from well separated sites meet form the diagram. Two refinements keep it usable:
//   - "well separated": the sites seen from two neighbouring cells must be further apart than
//     the robot's diameter (a gap the robot could not pass is no passage, and a bump smaller
//     than that grows no spur); an optional angle test (`separation_ratio`) prunes more, at
//     the price of cutting the axis that leads from a door into a large room;
//   - the two-cell-thick band where waves meet is thinned to one cell by deleting simple
//     points in order of increasing clearance, which keeps its topology, so the skeleton is
//     connected wherever the band is.
// Unknown cells are obstacles (unknown is never free).
#include <cstdint>
#include <optional>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::spare {

struct SkeletonOptions {
  /// sites closer than this (in cells) never make a skeleton cell
  double min_site_separation_cells = 2.5;
  /// sites must be further apart than this, metres (the robot's diameter)
  double min_gap_m = 0.0;
  /// when set, sites must also be further apart than ratio x clearance (1.0 ~ 60 degrees)
  std::optional<double> separation_ratio;
  /// skeleton cells with less clearance are dropped (the robot cannot be there), metres
  double min_clearance_m = 0.0;
};

struct Skeleton {
  int width = 0;
  int height = 0;
  /// 1 on skeleton cells, row-major like OccupancyGrid::data()
  std::vector<std::uint8_t> on;
  /// distance from each free cell centre to its nearest obstacle site, metres (0 on obstacles)
  std::vector<float> clearance_m;
  /// the indices of the skeleton cells, in increasing clearance
  std::vector<std::uint32_t> cells;
  [[nodiscard]] bool is_on(CellIndex c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height &&
           on[static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) +
              static_cast<std::size_t>(c.x)] != 0;
  }
};

/// Clearance of every cell by the wavefront alone (no skeleton), metres.
std::vector<float> wavefront_clearance(const OccupancyGrid& grid);

Skeleton compute_skeleton(const OccupancyGrid& grid, const SkeletonOptions& options = {});

}  // namespace centibots::spare
