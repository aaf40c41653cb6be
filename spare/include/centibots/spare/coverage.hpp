#pragma once
// What a set of search placements sees: the fraction of the reachable free cells that lie
// within camera range of some placement with a clear line of sight (the robot stops and
// turns 360 degrees, so the camera sees all around). Reachable means a robot of the given
// radius can get there: its centre moves through cells with clearance >= radius (the
// configuration space, as the TG's reachability filter) from the start, and the cells its
// body then covers count; a niche or gap narrower than the robot is not floor to search.
#include <optional>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"

namespace centibots::spare {

struct Coverage {
  std::size_t reachable_cells = 0;  ///< free cells a robot body can cover (see above)
  std::size_t seen_cells = 0;
  [[nodiscard]] double fraction() const {
    return reachable_cells == 0 ? 0.0 : static_cast<double>(seen_cells) / static_cast<double>(reachable_cells);
  }
  std::vector<std::uint8_t> seen;  ///< 1 on seen cells (grid layout)
};

/// `start_m` picks the free component; without it, the component of the first viewpoint.
/// robot_radius_m = 0 counts every free cell 4-connected to the start.
Coverage camera_coverage(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& viewpoints_m,
                         double range_m, const std::optional<Eigen::Vector2d>& start_m = std::nullopt,
                         double robot_radius_m = 0.0);

}  // namespace centibots::spare
