#include "centibots/mapping/mapper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "centibots/common/inflation.hpp"
#include "centibots/mapping/planner.hpp"

namespace centibots::mapping {

namespace {
/// Per cell of `coarse` (`factor` x `factor` cells of `map` each): the distance in metres from
/// its centre to the nearest obstacle of `map`, taken as the mean over its cells (exact
/// across a straight wall). Measured on the map's own cells, not the coarse ones, whose
/// walls are up to a coarse cell thicker (a coarse cell is occupied when any of its cells
/// is) and whose distances step by a coarse cell: clearance, hard and soft, then follows
/// the walls the laser saw.
std::vector<float> coarse_clearance_m(const OccupancyGrid& map, const OccupancyGrid& coarse,
                                      int factor, const InflationOptions& opt) {
  const std::vector<float> fine = obstacle_distance_m(map, opt);
  if (factor <= 1) return fine;
  std::vector<float> sum(coarse.cell_count(), 0.0f);
  std::vector<int> count(coarse.cell_count(), 0);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const std::size_t c = coarse.index({x / factor, y / factor});
      sum[c] += fine[map.index({x, y})];  // infinity (no obstacle anywhere) stays infinity
      ++count[c];
    }
  }
  for (std::size_t c = 0; c < sum.size(); ++c) sum[c] /= static_cast<float>(count[c]);
  return sum;
}
}  // namespace

OccupancyGrid passable(const PlanningView& view, double radius_m) {
  OccupancyGrid out = view.coarse;
  auto& data = out.data();
  const double limit = radius_m + 1e-6;  // a radius of exactly k cells includes the k-th ring
  const int occupied_min = InflationOptions{}.occupied_min_value;
  for (std::size_t i = 0; i < data.size(); ++i) {
    // the free test of inflate_obstacles: unknown stays unknown, walls stay walls
    if (data[i] >= 0 && data[i] < occupied_min && view.clearance_m[i] <= limit) {
      data[i] = OccupancyGrid::kOccupied;
    }
  }
  return out;
}

PlanningView build_planning_view(const OccupancyGrid& map, const MapperParams& params) {
  PlanningView view;
  const int factor =
      std::max(1, static_cast<int>(std::lround(params.planning_resolution_m / map.resolution_m())));
  view.coarse = downsample(map, factor);
  // Unknown is not inflated: frontier cells border unknown by definition, and a wall hiding
  // in the unknown is seen by the laser metres before the robot gets there.
  InflationOptions opt;
  opt.unknown_is_obstacle = false;
  const double hard_m = params.robot_radius_m + params.clearance_margin_m;
  view.clearance_m = coarse_clearance_m(map, view.coarse, factor, opt);
  view.inflated = passable(view, hard_m);
  view.squeezed = passable(view, params.robot_radius_m + 0.5 * view.coarse.resolution_m());
  view.weight.assign(view.clearance_m.size(), 1.0f);
  if (params.preferred_clearance_m > 0.0) {
    for (std::size_t i = 0; i < view.clearance_m.size(); ++i) {
      const double deficit = std::clamp((hard_m + params.preferred_clearance_m - view.clearance_m[i]) /
                                            params.preferred_clearance_m,
                                        0.0, 1.0);
      view.weight[i] = static_cast<float>(1.0 + params.clearance_weight * deficit);
    }
  }
  const int min_cells = std::max(
      1, static_cast<int>(std::ceil(params.min_frontier_length_m / view.coarse.resolution_m())));
  view.frontiers = find_frontiers(view.coarse, min_cells);
  return view;
}

namespace {
/// backoff_m straight away from the occupied cell of `coarse` nearest to p (within
/// 2 backoff_m), if that point and the way there are not occupied; nullopt otherwise
std::optional<Eigen::Vector2d> escape_point(const OccupancyGrid& coarse, const Eigen::Vector2d& p,
                                            double backoff_m) {
  const CellIndex c = coarse.cell_at(p);
  const int r = static_cast<int>(std::ceil(2.0 * backoff_m / coarse.resolution_m()));
  std::optional<Eigen::Vector2d> nearest;
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex o{c.x + dx, c.y + dy};
      if (!coarse.is_occupied(o)) continue;
      const double d = (coarse.cell_center(o) - p).norm();
      if (d < best && d > 1e-6) {
        best = d;
        nearest = coarse.cell_center(o);
      }
    }
  }
  if (!nearest) return std::nullopt;
  const Eigen::Vector2d dir = (p - *nearest).normalized();
  for (double s = coarse.resolution_m(); s <= backoff_m + 1e-9; s += coarse.resolution_m()) {
    if (coarse.is_occupied(coarse.cell_at(p + s * dir))) return std::nullopt;
  }
  return p + backoff_m * dir;
}
}  // namespace

MapperBehaviour::MapperBehaviour(std::uint32_t robot_id, MapperParams params, double start_time_s)
    : id_(robot_id), params_(std::move(params)), start_time_s_(start_time_s) {}

bool MapperBehaviour::blacklisted(const Eigen::Vector2d& p) const {
  auto near = [&](const Eigen::Vector2d& b) { return (b - p).norm() < params_.blacklist_radius_m; };
  return std::any_of(blacklist_.begin(), blacklist_.end(), near) ||
         std::any_of(stuck_list_.begin(), stuck_list_.end(),
                     [&](const GivenUp& g) { return g.active && near(g.at); });
}

void MapperBehaviour::give_up_stuck(const Eigen::Vector2d& goal) {
  for (GivenUp& g : stuck_list_) {
    if ((g.at - goal).norm() >= params_.blacklist_radius_m) continue;
    if (++g.tries >= params_.max_stuck_tries) {
      blacklist_.push_back(goal);
    }
    g.active = true;
    return;
  }
  if (params_.max_stuck_tries <= 1) {
    blacklist_.push_back(goal);
  } else {
    stuck_list_.push_back({goal});
  }
}

bool MapperBehaviour::retry_stuck() {
  bool any = false;
  for (GivenUp& g : stuck_list_) {
    if (g.active && g.tries < params_.max_stuck_tries) {
      g.active = false;
      any = true;
    }
  }
  return any;
}

bool MapperBehaviour::needs_goal(double now_s, const MapperPose& pose, bool waypoints_done,
                                 const OccupancyGrid* coarse) {
  if (status_ == MapperStatus::kBudgetSpent) return false;
  const bool periodic = now_s - goal_time_s_ >= params_.replan_period_s;
  if (!goal_) return periodic || status_ == MapperStatus::kExploring;
  const Eigen::Vector2d p(pose.x_m, pose.y_m);
  if (waypoints_done) {
    // Reached: whatever is still unknown here cannot be seen from here. The robot moves
    // freely again, so goals it gave up while stuck are worth another try.
    blacklist_.push_back(*goal_);
    reached_.push_back(*goal_);
    retry_stuck();
    committed_.reset();
    return true;
  }
  if ((p - progress_pos_).norm() >= params_.stuck_distance_m) {
    progress_pos_ = p;
    progress_time_s_ = now_s;
  } else if (now_s - progress_time_s_ > params_.stuck_period_s) {
    give_up_stuck(*goal_);
    escape_ = true;
    committed_.reset();
    return true;
  }
  if (coarse != nullptr) {
    const CellIndex g = coarse->cell_at(*goal_);
    bool still_frontier = false;
    // The goal may sit up to two cells off its frontier (see decide), hence radius 3.
    for (int dy = -3; dy <= 3 && !still_frontier; ++dy) {
      for (int dx = -3; dx <= 3; ++dx) {
        if (coarse->is_unknown({g.x + dx, g.y + dy})) still_frontier = true;
      }
    }
    if (!still_frontier && now_s - goal_time_s_ >= params_.min_replan_interval_s) return true;
  }
  return periodic;
}

MapperDecision MapperBehaviour::decide(const PlanningView& view, const MapperPose& pose,
                                       double now_s, const std::vector<FrontierClaim>& heard) {
  goal_time_s_ = now_s;
  if (params_.time_budget_s && now_s - start_time_s_ >= *params_.time_budget_s) {
    status_ = MapperStatus::kBudgetSpent;
    goal_.reset();
    committed_.reset();
    MapperDecision out;
    out.status = status_;
    return out;
  }
  const Eigen::Vector2d p(pose.x_m, pose.y_m);
  MapperDecision out = choose(view, p, now_s, heard);
  // Mapping ends only when no frontier is reachable, not because every reachable one was
  // once given up from a place the robot has since left (or is wedged in).
  if (out.status == MapperStatus::kNoFrontier && retry_stuck()) {
    out = choose(view, p, now_s, heard);
  }
  return out;
}

MapperDecision MapperBehaviour::choose(const PlanningView& view, const Eigen::Vector2d& p,
                                       double now_s, const std::vector<FrontierClaim>& heard) {
  MapperDecision out;
  const OccupancyGrid& grid = view.inflated;
  // The goal still being driven to, if any (not one reached or given up as stuck).
  const std::optional<Eigen::Vector2d> previous = committed_;
  std::vector<double> utility(view.frontiers.size());
  for (std::size_t i = 0; i < utility.size(); ++i) {
    utility[i] = frontier_utility(view.frontiers[i], grid.resolution_m(), params_.assignment);
  }
  // Per frontier, the least travel cost of a teammate whose claimed goal is on it (within
  // commitment_radius_m of one of its cells): that teammate is driving to this frontier.
  std::vector<double> claimed_cost(view.frontiers.size(), std::numeric_limits<double>::infinity());
  for (const FrontierClaim& c : heard) {
    if (c.robot == id_ || now_s - c.stamp_s > params_.claim_ttl_s) continue;
    const Eigen::Vector2d at(c.goal_x_m, c.goal_y_m);
    discount_near(view.frontiers, at, utility, params_.assignment);
    for (std::size_t i = 0; i < view.frontiers.size(); ++i) {
      const auto& cells = view.frontiers[i].cells;
      if (std::any_of(cells.begin(), cells.end(), [&](const CellIndex& fc) {
            return (grid.cell_center(fc) - at).norm() < params_.commitment_radius_m;
          })) {
        claimed_cost[i] = std::min(claimed_cost[i], c.cost_m);
      }
    }
  }
  bool skipped_taken = false;
  double best_cost = 0.0;
  // A frontier costlier than the best utility scores below zero, so a search bounded there
  // finds the optimum whenever that optimum scores >= 0 (the usual case, and much cheaper on
  // a big building); otherwise search the whole reachable map.
  const double max_utility =
      utility.empty() ? 0.0 : *std::max_element(utility.begin(), utility.end());
  double best = -std::numeric_limits<double>::infinity();
  std::optional<CellIndex> best_cell;
  std::optional<std::vector<Eigen::Vector2d>> path;
  bool best_squeezed = false;
  // The frontier's cheapest reachable cell on `field` (or one within two cells of it: frontier
  // cells hugging a wall are inflated away, the robot stops short and still sees them) that
  // is not blacklisted: a long frontier, a room seen through its door, is not given up
  // because the robot already stood at its near end.
  auto cheapest_cell = [&](const Frontier& f, const CostField& field, float& cost, CellIndex& cell) {
    for (const CellIndex& fc : f.cells) {
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const CellIndex c{fc.x + dx, fc.y + dy};
          if (field.reachable(grid, c) && field.at(grid, c) < cost &&
              !blacklisted(grid.cell_center(c))) {
            cost = field.at(grid, c);
            cell = c;
          }
        }
      }
    }
  };
  // `squeezed`: the cost field on view.squeezed, up to squeeze_reach_m. A frontier that only
  // a robot squeezing by on its bare body radius gets near (the apex of an acute corner of
  // walls) is a goal like any other for a robot near it, at that path's cost. Left for when
  // no other frontier was left (the fallback below), it cost a mapper a trip back across
  // the building at the end (ipa_office_a, 6 mappers: a 0.5 m frontier passed at 2 m at
  // 80 s, fetched from 40 m at 257 s, the last 55 s of the run).
  auto select = [&](const CostField& field, const CostField* squeezed) {
    best = -std::numeric_limits<double>::infinity();
    best_cell.reset();
    best_squeezed = false;
    for (std::size_t i = 0; i < view.frontiers.size(); ++i) {
      float cost = std::numeric_limits<float>::infinity();
      CellIndex cell;
      cheapest_cell(view.frontiers[i], field, cost, cell);
      bool on_squeezed = false;
      if (!std::isfinite(cost) && squeezed != nullptr) {
        cheapest_cell(view.frontiers[i], *squeezed, cost, cell);
        on_squeezed = std::isfinite(cost);
      }
      if (!std::isfinite(cost)) continue;
      double score = utility[i] - params_.assignment.cost_weight * cost;
      if (previous && (grid.cell_center(cell) - *previous).norm() < params_.commitment_radius_m) {
        score += params_.goal_commitment_m;
      }
      // A closer teammate is on its way to this frontier, and what it leaves unseen there
      // (Burgard's discounted utility) does not pay for this robot's travel: any frontier
      // nobody is closer to, however far, is better (someone must go there), and with none
      // the robot waits rather than follow the teammate (six mappers in a convoy behind
      // the last frontier).
      if (params_.yield_to_closer_claims && score < 0.0 && claimed_cost[i] <= cost) {
        skipped_taken = true;
        continue;
      }
      if (score > best) {
        best = score;
        best_cell = cell;
        best_cost = cost;
        best_squeezed = on_squeezed;
      }
    }
  };
  const double bound_m = max_utility + (previous ? params_.goal_commitment_m : 0.0);
  // Plans from the robot's cell (snapped half a metre). A robot that ended up where the
  // inflation closed in around it (between chairs and table legs that the laser resolved
  // after it drove in, or in a room whose door jambs, fully mapped now, leave less than the
  // clearance it came in with) plans once more with the body's own radius only, to squeeze
  // back out, rather than ending its mapping where it stands.
  auto plan_from = [&](const OccupancyGrid& g, bool with_squeezed) {
    skipped_taken = false;
    const CellIndex from = g.cell_at(p);
    // Squeezing is for a frontier near the robot only: a bounded search (cheap), and no path
    // off the clearance across the building while frontiers in the open are left.
    std::optional<CostField> squeezed;
    if (with_squeezed && params_.squeeze_reach_m > 0.0) {
      squeezed = cost_field(view.squeezed, from, 5, static_cast<float>(params_.squeeze_reach_m),
                            view.weight);
    }
    auto plan = [&](float max_cost_m) {
      select(cost_field(g, from, 5, max_cost_m, view.weight), squeezed ? &*squeezed : nullptr);
    };
    plan(static_cast<float>(bound_m / params_.assignment.cost_weight));
    if (!best_cell || best < 0.0) plan(std::numeric_limits<float>::infinity());
    if (best_cell) path = astar(best_squeezed ? view.squeezed : g, from, *best_cell, 5, view.weight);
  };
  plan_from(grid, true);
  if (!path) plan_from(view.squeezed, false);
  if (!path) {
    if (best_cell) give_up_stuck(grid.cell_center(*best_cell));
    status_ = !best_cell && skipped_taken ? MapperStatus::kWaiting : MapperStatus::kNoFrontier;
    goal_.reset();
    committed_.reset();
    out.status = status_;
    return out;
  }
  status_ = MapperStatus::kExploring;
  goal_ = grid.cell_center(*best_cell);
  // Progress is measured from when the robot took this frontier on: a periodic re-plan that
  // keeps it must not reset the stuck clock, or a wedged robot re-plans the same goal forever.
  if (!previous || (*goal_ - *previous).norm() >= params_.commitment_radius_m) {
    progress_pos_ = p;
    progress_time_s_ = now_s;
  }
  committed_ = goal_;
  out.status = status_;
  out.goal_m = *goal_;
  out.waypoints_m = thin_path(*path, params_.waypoint_stride_m);
  // The path starts at the start cell snapped into inflated free space: go there first, so a
  // robot pressed against a wall backs off before heading out (no corner cutting), and far
  // enough that the follower does not count the back-off as done before it moved (backoff_m).
  const Eigen::Vector2d to_free = path->front() - p;
  if (escape_) {
    escape_ = false;
    if (auto away = escape_point(view.coarse, p, params_.backoff_m)) {
      out.waypoints_m.insert(out.waypoints_m.begin(), *away);
    }
  } else if (to_free.norm() > 1e-6 && !grid.is_free(grid.cell_at(p))) {
    const Eigen::Vector2d back =
        p + to_free.normalized() * std::max(to_free.norm(), params_.backoff_m);
    out.waypoints_m.insert(out.waypoints_m.begin(),
                           grid.is_free(grid.cell_at(back)) ? back : path->front());
  }
  out.claim = FrontierClaim{id_, goal_->x(), goal_->y(), now_s, best_cost};
  return out;
}

bool MapperBehaviour::wants_scan(const MapperPose& pose, double stamp_s) const {
  if (!last_scan_pose_) return true;
  const double travel = std::hypot(pose.x_m - last_scan_pose_->x_m, pose.y_m - last_scan_pose_->y_m);
  const double turn = std::abs(std::remainder(pose.yaw_rad - last_scan_pose_->yaw_rad, 2.0 * M_PI));
  return travel >= params_.scan_min_travel_m || turn >= params_.scan_min_turn_rad ||
         stamp_s - last_scan_s_ >= params_.scan_max_interval_s;
}

ScanMessage MapperBehaviour::make_scan(const MapperPose& pose, double stamp_s,
                                       double angle_min_rad, double angle_increment_rad,
                                       double max_range_m, const std::vector<float>& ranges_m) {
  ScanMessage m;
  m.robot = id_;
  m.sequence = next_sequence_++;
  m.stamp_s = stamp_s;
  m.x_m = pose.x_m;
  m.y_m = pose.y_m;
  m.yaw_rad = pose.yaw_rad;
  m.angle_min_rad = angle_min_rad;
  m.angle_increment_rad = angle_increment_rad;
  m.max_range_m = max_range_m;
  m.ranges_mm = ranges_to_mm(ranges_m);
  last_scan_pose_ = pose;
  last_scan_s_ = stamp_s;
  return m;
}

}  // namespace centibots::mapping
