#pragma once
// The `mission` config section every mission process reads (commander, dispatchers, spare,
// map_publisher, robots): which building, where the command center is, how many team
// dispatchers, which stages. Dispatch mode and strategy live in the `dispatcher` section,
// which robots read too, so both ends agree.
#include <optional>
#include <string>

#include "centibots/common/config.hpp"
#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/dispatch/job.hpp"
#include "centibots/twin/commander.hpp"
#include "centibots/twin/failure_spec.hpp"

namespace centibots::twin {

struct MissionConfig {
  /// map_server YAML of the known building (search without mapping); unset: the shipped office.
  std::optional<std::string> map;
  /// Unset: the most open point of the map (world::most_open_point), as sim_world chooses.
  std::optional<dispatch::Point2> command_center_m;
  /// Team dispatchers 0..dispatchers-1; the commander splits the jobs among them.
  int dispatchers = 1;
  /// Robots the search placement is made for (SPARE's N_R*); unset: the robots registered
  /// when the search starts.
  std::optional<int> robots;
  /// The commander starts the search once this many robots are registered (or after
  /// start_timeout_s of sim time, with those there are).
  std::optional<int> wait_for_robots;
  double start_timeout_s = 60.0;
  bool protect = true;
  /// Protect only once every search job is done (else as soon as the OOI is reported).
  bool protect_after_search = true;
  double guard_fraction = kDefaultGuardFraction;  ///< CommanderConfig::guard_fraction
  /// Posts all occupied this long (sim seconds) ends the mission.
  double protect_hold_s = 20.0;
  /// The commander ends the mission at this sim time whatever happened.
  double max_sim_s = 3600.0;
  /// Robots: connectivity loss wait before driving home (paper 4.2: 2 min).
  double connectivity_wait_s = 120.0;
  /// Robots: with completions no dispatcher has confirmed, no work left and nothing heard for
  /// this long, drive back toward the start at once to report them (ours; 0: the paper's
  /// behaviour, wait connectivity_wait_s like any idle robot).
  double report_carry_after_s = 15.0;
  /// Robots: idle with nothing to report and nothing heard for this long, drive back toward
  /// the start until a dispatcher is heard and stay there as a radio link (ours, issue 5;
  /// longer than the chooser's retry_empty_after_s, or idle robots in reach, which hear a
  /// dispatcher only that often, would leave their posts; 0: the paper's connectivity_wait_s).
  double link_regain_after_s = 0.0;
  /// Robots: their region's tour done, on the link post the dispatcher planned for them
  /// (dispatcher.partition.links), wait this long for the network before heading back with
  /// unreported completions (robot::BrainConfig::link_post_hold_s; ours, issue 5).
  double link_post_hold_s = 40.0;
  /// Robots: an idle robot this close to the way of a robot jammed against it moves off it
  /// (robot/make_way.hpp; ours, 0: off, as in the paper).
  double make_way_clearance_m = 0.9;
  /// Stage 1, mapping (issue 6): the building is unknown; the commander waits until
  /// map_publisher (map_publisher.mode: fuse) says the fused map is final, then places the
  /// search on it. False: the known map (mission.map) from the start.
  bool mapping = false;
  /// Where the commander writes the run record (events.csv, summary.json); unset: nowhere.
  std::optional<std::string> record_dir;
  /// Failures to inject, in the order given (failure_spec.hpp).
  std::vector<FailureSpec> failures;
};

MissionConfig read_mission_config(const YAML::Node& root, ConfigErrors& errors);
/// The map file the mission names (or the shipped office).
std::string mission_map_file(const MissionConfig& config);
/// The command center on `grid`: the config's, or the most open point.
Expected<dispatch::Point2, std::string> mission_command_center(const MissionConfig& config, const OccupancyGrid& grid);

}  // namespace centibots::twin
