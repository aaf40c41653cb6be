#pragma once
// The exact distance from a point to the walls of a grid, the walls taken as the squares of
// its non-free cells (unknown and outside the map included): what sim_world's WallMap collides
// a body with. A robot plans on the walls inflated by its body radius and drives the polyline
// between the waypoints, so this is the ground truth that checks a planned line keeps the body
// off the real walls (the path planner's tests and bench/mission/path_clearance, issue 5).
// Unlike obstacle_distance_m (inflation.hpp), it takes any point, not only cell centres, and
// measures to a wall's edge, not its centre.
#include <Eigen/Core>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots {

/// Distance in metres from `p_m` to the nearest non-free cell square of `grid`, searched
/// within `window_cells` cells of p's cell: min(true distance, window_cells * resolution), so
/// a caller asks only as far as it cares (0 inside a wall). Cost (2 window_cells + 1)^2 cells.
double wall_distance_m(const OccupancyGrid& grid, const Eigen::Vector2d& p_m, int window_cells);

}  // namespace centibots
