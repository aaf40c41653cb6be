#pragma once
// An in-process mapping run: a World with M Pioneer mappers at the command center, each
// running MapperBehaviour on the central map (the radio is not modelled here: every scan
// reaches the fusion at once), until no mapper has a reachable frontier or the time limit.
// Used by the centibots_map_explore tool and the mapping benchmark.
#include <functional>
#include <optional>
#include <string>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/map_quality.hpp"
#include "centibots/mapping/mapper.hpp"
#include "centibots/mapping/wedge_watch.hpp"

namespace centibots::mapping {

struct ExplorationParams {
  int mapper_count = 4;
  std::uint64_t master_seed = 1;
  /// sim seconds
  double time_limit_s = 7200.0;
  /// the planning view is rebuilt from the fused map at most this often (sim seconds)
  double view_period_s = 2.0;
  /// Odometry noise on the mappers (sigma per metre / per radian); the scans are then fused
  /// at the odometry pose, as a real mapper would report them. Unset: exact poses.
  std::optional<double> odometry_sigma_per_m;
  /// A mapper drops the beams that end within a teammate's body radius plus this
  /// (teammate_mask.hpp: bodies fused as walls sealed doors and made frontiers that moved
  /// with the team). Unset: teammates are fused like walls.
  std::optional<double> teammate_mask_margin_m = 0.15;
  /// a mapper with no reachable frontier turns in place at this rate (rad/s) until it has
  /// one again (its laser sees 180 degrees), as the multi-process mapper does
  double idle_turn_radps = 0.6;
  /// a mapper wedged on its way backs off, then chooses again, as the mapper process does
  WedgeParams wedge;
  /// each mapper learns the goals the others reached (MapperBehaviour::teammate_reached);
  /// off: each finds out for itself that the unknown left there cannot be resolved
  bool share_reached = true;
  /// calls on_snapshot every this many sim seconds (and at the end)
  std::optional<double> snapshot_period_s;
  std::function<void(double time_s, const OccupancyGrid& map)> on_snapshot;
  /// Diagnostics (mapping_bench --trace): called with every goal decision of a mapper, and
  /// with every planning view built (the frontiers the mappers chose among).
  std::function<void(double time_s, std::size_t mapper, const MapperPose& pose,
                     const MapperDecision& decision)>
      on_decision;
  std::function<void(double time_s, const PlanningView& view)> on_view;
  /// polled every tick; true stops the run (result marked incomplete)
  std::function<bool()> cancel;
  MapperParams mapper;
  LogOddsParams fusion;
};

struct ExplorationResult {
  OccupancyGrid map;
  /// sim seconds until no mapper had a reachable frontier left on the map (or the limit)
  double time_s = 0.0;
  bool complete = false;
  MapQuality quality;
  std::size_t scans_fused = 0;
};

/// Runs the exploration on `truth` (the building the world simulates). Errors: world
/// creation or robot placement failed, or quality evaluation impossible.
Expected<ExplorationResult, std::string> run_exploration(const OccupancyGrid& truth,
                                                         const ExplorationParams& params);

}  // namespace centibots::mapping
