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
  /// calls on_snapshot every this many sim seconds (and at the end)
  std::optional<double> snapshot_period_s;
  std::function<void(double time_s, const OccupancyGrid& map)> on_snapshot;
  /// polled every tick; true stops the run (result marked incomplete)
  std::function<bool()> cancel;
  MapperParams mapper;
  LogOddsParams fusion;
};

struct ExplorationResult {
  OccupancyGrid map;
  /// sim seconds until every mapper reported no reachable frontier (or the limit)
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
