#include "centibots/mapping/exploration.hpp"

#include <cmath>

#include "centibots/common/rng.hpp"
#include "centibots/mapping/teammate_mask.hpp"
#include "centibots/world/world.hpp"

namespace centibots::mapping {

namespace {
MapperPose to_pose(const world::Pose2d& p) { return {p.x_m, p.y_m, p.yaw_rad}; }
}  // namespace

Expected<ExplorationResult, std::string> run_exploration(const OccupancyGrid& truth,
                                                         const ExplorationParams& params) {
  world::World::Params wp;
  wp.grid = truth;
  wp.master_seed = params.master_seed;
  wp.config.ooi.enabled = false;
  auto created = world::World::create(std::move(wp));
  if (!created) return unexpected("world: " + created.error().message);
  world::World& w = **created;

  world::RobotTypeConfig type = world::pioneer2();
  if (params.odometry_sigma_per_m) {
    type.odometry.distance_sigma_per_m = *params.odometry_sigma_per_m;
    type.odometry.yaw_sigma_per_rad = *params.odometry_sigma_per_m;
  }
  Rng rng = make_rng(params.master_seed, "map_explore_start");
  std::vector<MapperBehaviour> mappers;
  for (int i = 0; i < params.mapper_count; ++i) {
    const auto id = static_cast<world::RobotId>(i);
    auto pose = w.sample_free_pose(type.radius_m + 0.05, rng, w.command_center_m(), 3.0);
    if (!pose) return unexpected("placing mapper " + std::to_string(i) + ": " + pose.error().message);
    auto added = w.add_robot(id, type, *pose);
    if (!added) return unexpected("adding mapper " + std::to_string(i) + ": " + added.error().message);
    mappers.emplace_back(id, params.mapper, 0.0);
  }

  LogOddsMap fusion(truth.width(), truth.height(), truth.resolution_m(), truth.origin_m(),
                    params.fusion);
  std::vector<double> last_stamp(mappers.size(), -1.0);
  std::vector<bool> has_scan(mappers.size(), false);
  std::vector<FrontierClaim> claims;
  std::vector<Eigen::Vector2d> teammates;
  std::vector<WedgeWatch> wedges(mappers.size(), WedgeWatch(params.wedge));
  std::optional<PlanningView> view;
  double view_time_s = -1e18;
  bool map_changed = true;
  double next_snapshot_s = params.snapshot_period_s.value_or(0.0);
  ExplorationResult result;

  while (w.time_s() < params.time_limit_s) {
    if (params.cancel && params.cancel()) break;
    w.step();
    const double t = w.time_s();
    for (std::size_t i = 0; i < mappers.size(); ++i) {
      const auto id = static_cast<world::RobotId>(i);
      const world::LaserScan* scan = w.latest_laser(id);
      if (scan == nullptr || scan->stamp_s <= last_stamp[i]) continue;
      last_stamp[i] = scan->stamp_s;
      const auto state = w.robot(id);
      const MapperPose pose =
          to_pose(params.odometry_sigma_per_m ? state->odometry_pose : scan->pose);
      if (!mappers[i].wants_scan(pose, scan->stamp_s)) continue;
      std::vector<float> ranges = scan->ranges_m;
      if (params.teammate_mask_margin_m) {
        teammates.clear();
        for (std::size_t j = 0; j < mappers.size(); ++j) {
          if (j == i) continue;
          const auto other = w.robot(static_cast<world::RobotId>(j));
          const world::Pose2d& o = params.odometry_sigma_per_m ? other->odometry_pose : other->pose;
          teammates.emplace_back(o.x_m, o.y_m);
        }
        mask_teammates(ranges, {pose.x_m, pose.y_m}, pose.yaw_rad, scan->angle_min_rad,
                       scan->angle_increment_rad, teammates,
                       type.radius_m + *params.teammate_mask_margin_m);
      }
      const ScanMessage msg = mappers[i].make_scan(pose, scan->stamp_s, scan->angle_min_rad,
                                                   scan->angle_increment_rad, scan->max_range_m,
                                                   ranges);
      auto fused = fusion.fuse(msg);
      if (!fused) return unexpected(fused.error().to_string());
      has_scan[i] = true;
      map_changed = true;
    }
    auto refresh_view = [&] {
      if (!view || (map_changed && t - view_time_s >= params.view_period_s)) {
        view = build_planning_view(fusion.to_grid(), params.mapper);
        view_time_s = t;
        map_changed = false;
        if (params.on_view) params.on_view(t, *view);
      }
    };
    auto decide_for = [&](std::size_t i, const MapperPose& pose) {
      const auto id = static_cast<world::RobotId>(i);
      const MapperDecision d = mappers[i].decide(*view, pose, t, claims);
      if (params.on_decision) params.on_decision(t, i, pose, d);
      std::erase_if(claims, [&](const FrontierClaim& c) { return c.robot == mappers[i].id(); });
      if (d.status == MapperStatus::kExploring) {
        w.set_waypoints(id, d.waypoints_m);
        if (d.claim) claims.push_back(*d.claim);
      } else if (d.status == MapperStatus::kNoFrontier || d.status == MapperStatus::kWaiting) {
        // Turning in place, the laser (180 degrees, LMS200) sweeps round and its misses
        // clear what a speckle closed behind the robot; stopped, it never looks there. A
        // waiting mapper (a closer teammate has the frontiers left) turns there too.
        w.set_velocity(id, {0.0, params.idle_turn_radps});
      } else {
        w.stop(id);
      }
    };
    auto pose_of = [&](std::size_t i) {
      const auto state = w.robot(static_cast<world::RobotId>(i));
      return to_pose(params.odometry_sigma_per_m ? state->odometry_pose : state->pose);
    };
    bool all_done = true;
    for (std::size_t i = 0; i < mappers.size(); ++i) {
      if (!has_scan[i]) {
        all_done = false;
        continue;
      }
      const auto state = w.robot(static_cast<world::RobotId>(i));
      const MapperPose pose = pose_of(i);
      const auto wedge = wedges[i].step(t, {pose.x_m, pose.y_m}, mappers[i].status() == MapperStatus::kExploring);
      if (wedge == WedgeWatch::Step::kBackOffNow) {
        w.set_velocity(static_cast<world::RobotId>(i), {-params.wedge.backoff_mps, 0.0});
      }
      if (wedge == WedgeWatch::Step::kBackOffNow || wedge == WedgeWatch::Step::kBackingOff) {
        all_done = false;
        continue;
      }
      const bool force = wedge == WedgeWatch::Step::kBackedOff;
      if (force ||
          mappers[i].needs_goal(t, pose, state->waypoints_done, view ? &view->coarse : nullptr)) {
        refresh_view();
        decide_for(i, pose);
      }
      if (params.share_reached) {
        for (const Eigen::Vector2d& g : mappers[i].take_reached()) {
          for (std::size_t j = 0; j < mappers.size(); ++j) {
            if (j != i) mappers[j].teammate_reached(g);
          }
        }
      }
      if (mappers[i].status() == MapperStatus::kExploring) all_done = false;
    }
    if (all_done) {
      // Nobody is on the way to a frontier. The map is done when no mapper has one left to
      // go to on the latest map; the idle ones last looked up to replan_period_s ago, on an
      // older view, so all of them look again now, on one view, rather than the run waiting
      // until each happens to be idle at the same tick of its own re-polls.
      refresh_view();
      for (std::size_t i = 0; i < mappers.size(); ++i) {
        if (mappers[i].status() != MapperStatus::kNoFrontier &&
            mappers[i].status() != MapperStatus::kWaiting) {
          continue;
        }
        decide_for(i, pose_of(i));
        if (mappers[i].status() == MapperStatus::kExploring) all_done = false;
      }
    }
    if (params.snapshot_period_s && params.on_snapshot && t >= next_snapshot_s) {
      params.on_snapshot(t, fusion.to_grid());
      next_snapshot_s += *params.snapshot_period_s;
    }
    if (all_done) {
      result.complete = true;
      break;
    }
  }
  result.time_s = w.time_s();
  result.map = fusion.to_grid();
  result.scans_fused = fusion.fused_count();
  if (params.on_snapshot) params.on_snapshot(result.time_s, result.map);
  auto q = evaluate_map(result.map, truth, w.command_center_m());
  if (!q) return unexpected(q.error());
  result.quality = *q;
  return result;
}

}  // namespace centibots::mapping
