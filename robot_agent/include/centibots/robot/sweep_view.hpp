#pragma once
// What a camera sweep sees, compared between two places: the test behind a search-for that
// could not reach its node and sweeps from where it stands instead (acts.hpp). The paper's
// search-for(robot, OOI, node) rotates 360 degrees at the node (section 3); a sweep from
// elsewhere only stands in for it when it sees what the sweep at the node would have seen.
#include <Eigen/Core>

#include "centibots/robot/path_planner.hpp"

namespace centibots::robot {

/// True when a free cell near each place (PathPlanner::free_cell_near) sees the other's.
[[nodiscard]] bool in_straight_sight(const PathPlanner& planner, const Eigen::Vector2d& a_m,
                                     const Eigen::Vector2d& b_m);

/// The fraction of a 360-degree sweep's view at `node_m` (within `range_m`, on the planner's
/// grid) that a sweep at `here_m` sees too. The node's view is sampled along rays from the
/// node out to the first blocked cell or `range_m`; a sample counts as seen from `here_m`
/// when it is within `range_m` of it and in its straight sight. 1 at the node itself; 0 when
/// either place has no free cell near it.
[[nodiscard]] double shared_sweep_view(const PathPlanner& planner, const Eigen::Vector2d& here_m,
                                       const Eigen::Vector2d& node_m, double range_m);

}  // namespace centibots::robot
