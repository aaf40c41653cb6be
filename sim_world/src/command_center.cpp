#include "centibots/world/command_center.hpp"

#include "centibots/world/wall_map.hpp"

namespace centibots::world {

std::optional<Eigen::Vector2d> most_open_point(const WallMap& walls) {
  const OccupancyGrid& g = walls.grid();
  double best = -1.0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const double c = walls.blocked({x, y}) ? -1.0 : walls.center_clearance_m({x, y});
      if (c > best) {
        best = c;
        at = g.cell_center({x, y});
      }
    }
  }
  if (best <= 0.0) return std::nullopt;
  return at;
}

std::optional<Eigen::Vector2d> most_open_point(const OccupancyGrid& grid) { return most_open_point(WallMap(grid)); }

}  // namespace centibots::world
