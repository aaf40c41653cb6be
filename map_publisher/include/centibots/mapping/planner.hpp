#pragma once
// Path costs for mappers on their own (inflated) map: a Dijkstra cost field from a robot to
// every free cell, for ranking frontiers by travel cost (Burgard et al. 2005 use exactly
// this), and A* for the path to the chosen one. 8-connected, no corner cutting.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::mapping {

/// Travel cost in metres from the start to each cell (infinity where unreachable).
struct CostField {
  std::vector<float> cost_m;
  [[nodiscard]] bool reachable(const OccupancyGrid& g, CellIndex c) const;
  [[nodiscard]] float at(const OccupancyGrid& g, CellIndex c) const { return cost_m[g.index(c)]; }
};

/// Dijkstra over the free cells of `grid` from `start` (snapped to the nearest free cell
/// within `snap_radius_cells` when the start itself is not free, e.g. inflated away).
/// Cells costlier than `max_cost_m` are left unexpanded (infinite): a bounded search for
/// when only nearby goals can win. `cell_weight` (empty, or one value >= 1 per cell)
/// multiplies the length of each move into a cell: a soft cost that keeps paths off walls
/// where there is room and still lets them through a narrow door (PlanningView::weight).
CostField cost_field(const OccupancyGrid& grid, CellIndex start, int snap_radius_cells = 3,
                     float max_cost_m = std::numeric_limits<float>::infinity(),
                     std::span<const float> cell_weight = {});

/// A* path of cell centres from start to goal over free cells (start snapped as above),
/// with the same `cell_weight`; nullopt when unreachable.
std::optional<std::vector<Eigen::Vector2d>> astar(const OccupancyGrid& grid, CellIndex start,
                                                  CellIndex goal, int snap_radius_cells = 3,
                                                  std::span<const float> cell_weight = {});

/// Keeps every `stride_m`-th point of a dense path (and its last point): the waypoints a
/// robot is given.
std::vector<Eigen::Vector2d> thin_path(const std::vector<Eigen::Vector2d>& path, double stride_m);

/// The nearest free cell to `c` within `radius` cells (c itself when free).
std::optional<CellIndex> snap_to_free(const OccupancyGrid& grid, CellIndex c, int radius);

}  // namespace centibots::mapping
