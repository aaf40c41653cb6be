#pragma once
// The `sim_world` config section: which building, which world settings, which robot types,
// how fast to run and how often to publish.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"
#include "centibots/world/robot_type.hpp"
#include "centibots/world/world_config.hpp"

namespace centibots {

struct StartPose {
  int robot_id = 0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

struct SimWorldConfig {
  /// map_server YAML of the true building; unset means the shipped office.
  std::optional<std::string> map;
  world::WorldConfig world;
  /// Robot types by name; amigobot and pioneer2 are always there (their defaults).
  std::map<std::string, world::RobotTypeConfig> robot_types;
  /// Sim seconds per wall second. The paper's runs were real time (1).
  double real_time_factor = 1.0;
  /// Ignore real_time_factor and step as fast as the CPU allows.
  bool as_fast_as_possible = false;
  /// Each body's state is published this often (sim seconds), and at once on events
  /// (waypoints reached, bumped, died, a new command).
  double state_period_s = 1.0;
  /// ... but a periodic state goes out no more often than this, in wall seconds per robot.
  double state_min_wall_period_s = 0.1;
  /// A body that has not moved since its last state is repeated only this often (sim s);
  /// events and commands still answer at once. Its battery drifts meanwhile (idle drain):
  /// 5 s of staleness is far below any battery threshold's margin.
  double state_still_period_s = 5.0;
  /// The clock topic is published this often, in wall seconds. Every process reads it, so
  /// at 200 robots each sample costs 200 deliveries; followers extrapolate in between (for
  /// up to 1 wall s, services/dds_clock.cpp, so this must stay well below that).
  double clock_period_wall_s = 0.5;
  /// Ground truth (poses, batteries, links), sim seconds...
  double ground_truth_period_s = 1.0;
  /// ... and no more often than this in wall seconds: at 300x, one per sim second would be
  /// 300 snapshots a second, each listing every radio link (O(N^2) in a crowd).
  double ground_truth_min_wall_period_s = 0.2;
  /// Radio statistics to the log, sim seconds...
  double stats_log_period_s = 10.0;
  /// ... and no more often than this in wall seconds (flat out with no robots yet, 10 sim
  /// seconds pass in a millisecond).
  double stats_log_min_wall_period_s = 1.0;
  /// Robots without an explicit start pose start at a seeded free pose within this distance
  /// of the command center (the paper's robots all started from one place).
  double start_within_m = 6.0;
  std::vector<StartPose> start_poses;
};

SimWorldConfig read_sim_world_config(const YAML::Node& root, ConfigErrors& errors);

}  // namespace centibots
