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
// drives back to where it started and waits there (the room of the command center: out of
// the explorers' way, and in radio range of the base). The mappers share their scans with
// each other and with the map_publisher by digest exchange (mapping/scan_sync.hpp), so each
// plans on what the team has seen wherever a radio route exists. When the map_publisher says
// the map is final, run_mapper returns and the robot becomes an explorer for the search
// (explore_after), so every robot of the team searches.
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
  /// when the map is final the process switches to the explorer role (the search brain)
  bool explore_after = true;
  /// the scan digest goes to the map_publisher and every known peer mapper this often (sim s)
  double sync_period_s = 2.0;
  /// scans sent at most in answer to one digest
  std::size_t sync_max_scans = 120;
  /// Beams ending on a teammate (where its scans heard over the radio put it, grown by how
  /// far it may have moved since: mapping::TeammatePoses) are dropped before the own scan is
  /// fused and sent, as the in-process explorer does (teammate_mask.hpp): bodies fused as
  /// walls sealed doors. Null: teammates are fused like walls.
  std::optional<double> teammate_mask_margin_m = 0.15;
  /// a teammate not heard of for longer than this is not masked (sim seconds)
  double teammate_pose_max_age_s = 6.0;
  /// how fast a teammate may have driven since it was heard (sim_world's pioneer2)
  double teammate_max_speed_mps = 0.75;
  mapping::ScanUplinkParams uplink;
  mapping::MapperParams behaviour;
};

MapperRunnerConfig read_mapper_runner_config(const YAML::Node& root, ConfigErrors& errors);

struct MapperExit {
  /// exit status (2 for a config or map error, logged)
  int status = 0;
  /// the map is final and the robot goes on as an explorer
  bool explore_next = false;
  /// where the robot started (the command center's room)
  std::optional<Eigen::Vector2d> home_m;
};

/// Runs until stop, or until the map is final when `mapper.explore_after`.
MapperExit run_mapper(ProcessContext& ctx, const twin::MissionConfig& mission, int robot_id, LinkedBody& body,
                      radio::Transport& transport);

}  // namespace centibots
