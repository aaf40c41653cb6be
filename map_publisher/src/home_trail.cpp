#include "centibots/mapping/home_trail.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "centibots/mapping/planner.hpp"

namespace centibots::mapping {

HomeTrail::HomeTrail(HomeTrailParams params) : params_(params) {
  if (!(params_.spacing_m > 0) || !(params_.join_radius_m >= 0)) {
    throw std::invalid_argument("HomeTrail: spacing_m must be > 0 and join_radius_m >= 0");
  }
}

void HomeTrail::record(const Eigen::Vector2d& p_m) {
  if (!p_m.allFinite()) return;
  if (points_.empty()) {
    points_.push_back(p_m);
    return;
  }
  // Back near an earlier pose: what was driven since then is a loop the way home skips.
  // Checked at every pose, not only at kept ones, which may pass an earlier pose by.
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    if ((p_m - points_[i]).norm() <= params_.join_radius_m) {
      points_.resize(i + 1);
      ++loops_cut_;
      return;
    }
  }
  if ((p_m - points_.back()).norm() >= params_.spacing_m) points_.push_back(p_m);
}

std::vector<Eigen::Vector2d> HomeTrail::way_back() const { return {points_.rbegin(), points_.rend()}; }

std::string_view to_string(HomeRoute r) {
  switch (r) {
    case HomeRoute::kPlanned: return "a plan on the own map";
    case HomeRoute::kSqueezed: return "a plan at the body's own radius";
    case HomeRoute::kTrailJoined: return "a plan to the own trail, then the trail back";
    case HomeRoute::kTrail: return "the own trail back";
    case HomeRoute::kNone: return "none";
  }
  return "?";
}

namespace {

int cells(const OccupancyGrid& g, double m) { return static_cast<int>(std::ceil(m / g.resolution_m())); }

/// A dense path on `grid` from the robot's (snapped) cell to home or, when home is not free
/// there or not reached (a pocket among parked robots), to the reachable free cell nearest
/// to home within goal_snap_m.
std::optional<std::vector<Eigen::Vector2d>> plan_on(const OccupancyGrid& grid, const Eigen::Vector2d& here_m,
                                                    const Eigen::Vector2d& home_m, const HomePlanParams& params,
                                                    Eigen::Vector2d& goal_m) {
  const auto start = snap_to_free(grid, grid.cell_at(here_m), cells(grid, params.start_snap_m));
  if (!start) return std::nullopt;
  const CellIndex home = grid.cell_at(home_m);
  const CostField field = cost_field(grid, *start, 0);
  std::optional<CellIndex> goal;
  if (field.reachable(grid, home)) {
    goal = home;
  } else {
    const int r = cells(grid, params.goal_snap_m);
    int best_d2 = std::numeric_limits<int>::max();
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const int d2 = dx * dx + dy * dy;
        const CellIndex c{home.x + dx, home.y + dy};
        if (d2 > r * r || d2 >= best_d2 || !field.reachable(grid, c)) continue;
        best_d2 = d2;
        goal = c;
      }
    }
  }
  if (!goal) return std::nullopt;
  auto path = astar(grid, *start, *goal, 0);
  if (path) goal_m = *goal == home ? home_m : grid.cell_center(*goal);
  return path;
}

}  // namespace

HomePlan plan_home(const PlanningView& view, const Eigen::Vector2d& here_m, const Eigen::Vector2d& home_m,
                   const HomeTrail& trail, const HomePlanParams& params) {
  HomePlan plan;
  if (auto p = plan_on(view.inflated, here_m, home_m, params, plan.goal_m)) {
    plan.route = HomeRoute::kPlanned;
    plan.path_m = std::move(*p);
    return plan;
  }
  // At the body's own radius when the clearance leaves no way: a mapper that squeezed in to
  // a frontier (MapperParams::squeeze_reach_m) squeezes out again. Without this, one turned
  // in place from 754 s to the mapping stage's cut, holding 2092 scans (100 robots, seed 7,
  // 2026-12-21).
  if (auto p = plan_on(view.squeezed, here_m, home_m, params, plan.goal_m)) {
    plan.route = HomeRoute::kSqueezed;
    plan.path_m = std::move(*p);
    return plan;
  }
  if (trail.empty()) return plan;
  const auto& pts = trail.points();
  plan.goal_m = pts.front();
  // Join the trail where it is nearest home (by the trail) of the poses the map still
  // reaches: from there on it is the way the robot came.
  const OccupancyGrid& g = view.squeezed;
  if (const auto start = snap_to_free(g, g.cell_at(here_m), cells(g, params.start_snap_m))) {
    const CostField field = cost_field(g, *start, 0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const CellIndex c = g.cell_at(pts[i]);
      if (!field.reachable(g, c)) continue;
      auto p = astar(g, *start, c, 0);
      if (!p) continue;
      plan.route = HomeRoute::kTrailJoined;
      plan.joined_at_m = pts[i];
      plan.path_m = std::move(*p);
      for (std::size_t j = i; j-- > 0;) plan.path_m.push_back(pts[j]);
      return plan;
    }
  }
  plan.route = HomeRoute::kTrail;
  plan.path_m = trail.way_back();
  return plan;
}

}  // namespace centibots::mapping
