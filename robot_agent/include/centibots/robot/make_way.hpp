#pragma once
// Making way (ours; the paper's robots met in corridors too, but it does not say how they got
// past each other). A robot pressed against a body on its way broadcasts where it is and the
// next metres of its planned path (MakeWay). An idle robot that stands within the clearance
// of that way drives to the nearest spot off it, against a wall. Without this, 20 idle robots
// parked in one corridor after the search held two guard posts unreachable for good in a
// 100-robot protect stage: the jammed robot gave its job back, was the closest robot again,
// and jammed again.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "centibots/robot/path_planner.hpp"

namespace centibots::robot {

struct MakeWayParams {
  /// An idle robot closer than this to the asker's way moves off it to at least this far
  /// (two bodies pass in a corridor with this much room; 0 turns making way off).
  double clearance_m = 0.9;
  /// The spot it drives to is at most this far from where it stands.
  double max_move_m = 4.0;
  /// The asker describes this much of its path ahead...
  double way_ahead_m = 5.0;
  /// ...and asks again after this long if it is still pressed against something.
  double ask_period_s = 3.0;
  /// At most this many points in a MakeWay (longer ones are refused as malformed).
  std::size_t max_points = 12;
};

/// Distance from `p` to the polyline through `way` (a single point: the distance to it).
double distance_to_way(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& way);

/// Where the asker is and points every metre along `path` (the cells of the path it drives,
/// Act::planned_path) from the cell nearest it, up to way_ahead_m; just `here_m` without one.
std::vector<Eigen::Vector2d> way_ahead(const std::vector<Eigen::Vector2d>* path, const Eigen::Vector2d& here_m,
                                       const MakeWayParams& params);

/// The free cell nearest `here_m` (within max_move_m, in straight sight of it) at least
/// clearance_m from `way`, preferring cells against a wall; nullopt when there is none.
std::optional<Eigen::Vector2d> spot_off_way(const PathPlanner& planner, const Eigen::Vector2d& here_m,
                                            const std::vector<Eigen::Vector2d>& way, const MakeWayParams& params);

}  // namespace centibots::robot
