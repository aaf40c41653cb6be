#pragma once
// Grid traversal of a ray (Amanatides & Woo 1987, the same traversal sim_world's laser
// uses), so the cells a beam is fused into are the cells it actually crossed.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::mapping {

/// Calls visit(cell) for each in-bounds cell the segment origin + t * dir, t in [0, length_m),
/// enters, in order. `dir` must be a unit vector. Stops when the ray leaves the grid.
template <class Visit>
void trace_ray(const OccupancyGrid& grid, const Eigen::Vector2d& origin_m,
               const Eigen::Vector2d& dir, double length_m, Visit&& visit) {
  const double res = grid.resolution_m();
  CellIndex c = grid.cell_at(origin_m);
  const Eigen::Vector2d rel = (origin_m - grid.origin_m()) / res;
  const int step_x = dir.x() > 0 ? 1 : -1;
  const int step_y = dir.y() > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dt_x = dir.x() != 0.0 ? std::abs(res / dir.x()) : kInf;
  const double dt_y = dir.y() != 0.0 ? std::abs(res / dir.y()) : kInf;
  double t_x = dir.x() != 0.0
                   ? ((step_x > 0 ? (c.x + 1 - rel.x()) : (rel.x() - c.x)) * res) / std::abs(dir.x())
                   : kInf;
  double t_y = dir.y() != 0.0
                   ? ((step_y > 0 ? (c.y + 1 - rel.y()) : (rel.y() - c.y)) * res) / std::abs(dir.y())
                   : kInf;
  double t = 0.0;
  while (t < length_m) {
    if (!grid.in_bounds(c)) return;
    visit(c);
    if (t_x < t_y) {
      t = t_x;
      t_x += dt_x;
      c.x += step_x;
    } else {
      t = t_y;
      t_y += dt_y;
      c.y += step_y;
    }
  }
}

}  // namespace centibots::mapping
