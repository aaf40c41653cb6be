#pragma once
// The mapper role of a robot process (issue 6): frontier exploration (mapping::
// MapperBehaviour, Burgard et al. 2005 utility discounted near the other mappers' claims) on
// the robot's own copy of the growing map, fed by its laser (body link) and by the scans
// of the other mappers relayed by the map_publisher; its keyframe scans go to the
// map_publisher through an acknowledged store-and-forward uplink (mapping::ScanUplink).
// Coordination goes through the map_publisher: each mapper sends its frontier claim there,
// the map_publisher relays it to the other mappers. Mapping ends for the robot when no
// reachable frontier is left (for `done_after_s`), or its time or battery budget is spent;
// it then flushes its uplink, reports MapperDone until the map_publisher has every scan,
// drives back to where it started and idles there (the room of the command center: out of
// the explorers' way, and in radio range of the base).
#include <optional>

#include "centibots/common/config.hpp"
#include "centibots/common/radio.hpp"
#include "centibots/mapping/mapper.hpp"
#include "centibots/mapping/scan_uplink.hpp"
#include "centibots/services/process.hpp"
#include "centibots/twin/mission_config.hpp"
#include "linked_body.hpp"

namespace centibots {

/// The `mapper` config section (read by mapper robots only).
struct MapperRunnerConfig {
  /// mapping ends for this robot after this much sim time since it started; null: no budget
  std::optional<double> time_budget_s;
  /// mapping ends when the battery falls below this (the robot still has to drive home)
  double battery_reserve = 0.2;
  /// no reachable frontier this long (sim seconds) ends mapping: the others' scans may still
  /// open one (a relayed scan often does, near a door another mapper just passed)
  double done_after_s = 20.0;
  /// the planning view is rebuilt from the own map at most this often (sim seconds)
  double view_period_s = 2.0;
  /// the brain steps this often (sim seconds)
  double step_period_s = 0.1;
  /// MapperDone is repeated this often until acknowledged complete (sim seconds)
  double done_repeat_s = 2.0;
  /// after mapping: drive back to the start pose (true) or stop where it is
  bool return_home = true;
  mapping::ScanUplinkParams uplink;
  mapping::MapperParams behaviour;
};

MapperRunnerConfig read_mapper_runner_config(const YAML::Node& root, ConfigErrors& errors);

/// Runs until stop; returns the exit status (2 for a config or map error, logged).
int run_mapper(ProcessContext& ctx, const twin::MissionConfig& mission, int robot_id, LinkedBody& body,
               radio::Transport& transport);

}  // namespace centibots
