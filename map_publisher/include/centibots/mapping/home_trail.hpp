#pragma once
// The way home of a mapper whose budget is spent (issue 6, session 10). It plans on its own
// map, and there the way home can be shut where the robot drove: at the end of mapping the
// start room holds the ~94 explorers that waited there, whose bodies the lasers saw and the
// own map holds as walls (the teammate mask removes only mappers), so the home cell lies
// inside their inflation and astar refused it (100 robots, seed 7, 2026-12-21: mappers 2
// and 4 turned in place in the start room, 4-5 m from home, till the map was final).
//
// Two remedies, in plan_home: home blocked on the map is replaced by the reachable free
// cell nearest to it within a metre or two; and when no plan exists at all, the robot
// drives back along its own trail — where it drove is traversable, whatever the map says
// now — joining it by a plan at the trail point nearest home that the map still reaches.
#include <Eigen/Core>
#include <cstddef>
#include <string_view>
#include <vector>

#include "centibots/mapping/mapper.hpp"

namespace centibots::mapping {

struct HomeTrailParams {
  /// a pose is kept once it is this far from the last kept one
  double spacing_m = 0.5;
  /// back within this of a kept pose, the trail is cut back to it (the loop driven since
  /// is not needed to get home). Under the 0.6 m that two body centres on either side of a
  /// one-cell wall are apart, so a cut never joins two sides of a wall.
  double join_radius_m = 0.4;
};

/// The robot's own poses from home on, thinned, with loops cut: a way home it is known to
/// have driven.
class HomeTrail {
 public:
  explicit HomeTrail(HomeTrailParams params = {});

  /// The robot is at `p_m`. The first pose recorded is home.
  void record(const Eigen::Vector2d& p_m);

  [[nodiscard]] const std::vector<Eigen::Vector2d>& points() const { return points_; }
  [[nodiscard]] bool empty() const { return points_.empty(); }
  /// how often the trail was cut back to an earlier pose
  [[nodiscard]] std::size_t loops_cut() const { return loops_cut_; }
  /// The kept poses from the latest back to home.
  [[nodiscard]] std::vector<Eigen::Vector2d> way_back() const;

 private:
  HomeTrailParams params_;
  std::vector<Eigen::Vector2d> points_;
  std::size_t loops_cut_ = 0;
};

struct HomePlanParams {
  /// a robot whose own cell the inflation closed is planned from the nearest free cell
  /// within this (as the explorer's planner does)
  double start_snap_m = 0.5;
  /// home itself not free on the map (robots parked on or next to it): the goal is the
  /// reachable free cell nearest to home within this
  double goal_snap_m = 1.5;
};

enum class HomeRoute {
  kPlanned,          ///< a plan on view.inflated
  kSqueezed,         ///< a plan on view.squeezed (the body's own radius)
  kTrailJoined,      ///< a plan to a trail pose, then the trail back from there
  kTrail,            ///< the trail back from where the robot is (nothing on the map reaches it)
  kNone,             ///< no plan and no trail
};
std::string_view to_string(HomeRoute r);

struct HomePlan {
  HomeRoute route = HomeRoute::kNone;
  /// dense: cell centres of a plan, then trail poses (thin before following)
  std::vector<Eigen::Vector2d> path_m;
  /// where the path ends: home, or the free cell next to it that stands in for it
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  /// kTrailJoined: where the plan meets the trail
  Eigen::Vector2d joined_at_m = Eigen::Vector2d::Zero();
};

/// The way from `here_m` to `home_m`: a plan on view.inflated, else on view.squeezed (each
/// to home or, home blocked, to the nearest free cell reachable within goal_snap_m of it),
/// else the trail joined by a plan on view.squeezed, else the trail back from its end.
HomePlan plan_home(const PlanningView& view, const Eigen::Vector2d& here_m, const Eigen::Vector2d& home_m,
                   const HomeTrail& trail, const HomePlanParams& params = {});

}  // namespace centibots::mapping
