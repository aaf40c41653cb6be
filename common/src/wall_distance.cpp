#include "centibots/common/wall_distance.hpp"

#include <algorithm>
#include <cmath>

namespace centibots {

double wall_distance_m(const OccupancyGrid& grid, const Eigen::Vector2d& p_m, int window_cells) {
  const CellIndex c = grid.cell_at(p_m);
  const double res = grid.resolution_m();
  // A wall cell outside the window is at least window_cells * res away (p lies in cell c),
  // so starting from that cap makes the result exact up to it.
  double best2 = std::pow(window_cells * res, 2);
  for (int dy = -window_cells; dy <= window_cells; ++dy)
    for (int dx = -window_cells; dx <= window_cells; ++dx) {
      const CellIndex k{c.x + dx, c.y + dy};
      if (grid.is_free(k)) continue;  // is_free is false outside the grid: the border is a wall
      const double x0 = grid.origin_m().x() + k.x * res;
      const double y0 = grid.origin_m().y() + k.y * res;
      const double ex = std::max({x0 - p_m.x(), 0.0, p_m.x() - (x0 + res)});
      const double ey = std::max({y0 - p_m.y(), 0.0, p_m.y() - (y0 + res)});
      best2 = std::min(best2, ex * ex + ey * ey);
    }
  return std::sqrt(best2);
}

}  // namespace centibots
