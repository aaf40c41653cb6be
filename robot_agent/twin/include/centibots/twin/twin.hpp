#pragma once
// The in-process twin (DESIGN.md, "One brain, two bodies"): one World, N robot brains,
// K team dispatchers and the commander, wired on one thread over the world's radio medium
// (WorldRadioHub), seeded, stepping as fast as the CPU allows.
#include <optional>
#include <string>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/twin/commander.hpp"
#include "centibots/twin/failure_spec.hpp"
#include "centibots/twin/mission_record.hpp"

namespace centibots::twin {

struct TwinConfig {
  std::string map_yaml = "config/buildings/office.yaml";
  int robots = 20;
  int dispatchers = 1;
  dispatch::DispatchMode mode = dispatch::DispatchMode::managed;
  dispatch::StrategyKind strategy = dispatch::StrategyKind::clustering;
  bool congestion = true;
  /// The radio's range with no wall in between (world::RadioConfig::range_m); unset: the
  /// world's default. A short range puts guard posts beyond the base station's reach.
  std::optional<double> radio_range_m;
  std::uint64_t seed = 1;
  /// Failure injection (failure_spec.hpp). The twin honours kill of robot_agent and
  /// dispatcher, drain_battery and radio_blackout; kills of other roles are listed in
  /// TwinResult::failures_not_honoured.
  std::vector<FailureSpec> failures;
  /// Shorthand for one more failure: this fraction of the robots is killed at kill_at_s.
  std::optional<double> kill_fraction;
  double kill_at_s = 60.0;
  /// A dead dispatcher is noticed this long after it dies (the registry lease, in processes).
  double dispatcher_lease_s = 5.0;
  /// Stream the record to this folder while the run goes (events.csv, events.jsonl).
  std::optional<std::string> record_dir;
  /// Record the radio load of every sim second (EventKind::kRadioLoad).
  bool radio_load_events = true;
  /// Run the protect stage after the search (else stop when the search is complete).
  bool protect = true;
  /// The protect stage ends this long after every post is occupied.
  double protect_hold_s = 10.0;
  /// Guard posts: at most this fraction of the live robots (MissionConfig::guard_fraction).
  double guard_fraction = kDefaultGuardFraction;
  double max_sim_s = 3600.0;
  /// Start the protect stage once the whole search is done (else as soon as the OOI is found).
  bool protect_after_search = true;
  double requeue_after_s = 30.0;
  /// The mission YAML's `dispatcher` section, when one was given: every team dispatcher starts
  /// from it (as the dispatcher processes do); mode, strategy and requeue_after_s above win.
  std::optional<dispatch::DispatcherConfig> dispatcher;
  /// The robots' connectivity wait (paper 4.2 uses 2 min; the twin's building is small and
  /// its radio short, so robots head back sooner by default).
  double connectivity_wait_s = 30.0;
  double report_carry_after_s = 15.0;  ///< MissionConfig::report_carry_after_s
  double link_regain_after_s = 0.0;    ///< MissionConfig::link_regain_after_s
  double link_post_hold_s = 40.0;      ///< MissionConfig::link_post_hold_s
  double make_way_clearance_m = 0.9;   ///< MissionConfig::make_way_clearance_m
  /// Print what the brains tell (why a job was given back, where) to stderr, with sim time.
  bool brain_events = false;
  /// Write what every robot does to this CSV file, once per sim second and at each job done in
  /// the field (where the time goes: driving, rotating, idle, heading back to report).
  std::optional<std::string> timeline_csv;
};

struct TwinResult {
  MissionRecord record;
  std::optional<double> search_completion_s;  ///< when the dispatchers had heard of every search job
  /// When robots had finished every search job in the field (ground truth; the news may reach
  /// the command center later, when the robots are back in radio contact).
  std::optional<double> search_done_in_field_s;
  std::optional<double> ooi_found_s;
  std::optional<double> protect_complete_s;  ///< every guard post occupied
  std::size_t search_jobs = 0;
  std::size_t search_jobs_done = 0;
  std::size_t guard_posts = 0;
  std::size_t guard_posts_occupied = 0;  ///< as the dispatchers' rosters have it
  /// Ground truth at the end: guard posts with at least one robot guarding there (a live
  /// robot in guarding mode whose body stands within guard_reach_m of the post), and posts
  /// with two or more.
  std::size_t guard_posts_held_truth = 0;
  std::size_t guard_posts_doubled_truth = 0;
  std::size_t replacements_created = 0;  ///< replace jobs, summed over the dispatchers
  /// News of posts handed over beyond radio reach that reached a dispatcher (PostHandover).
  std::size_t handovers_heard = 0;
  std::size_t robots_killed = 0;
  std::size_t dispatchers_killed = 0;
  std::size_t batteries_drained = 0;
  std::vector<std::string> failures_not_honoured;
  double sim_time_s = 0.0;
  double wall_s = 0.0;
  double lower_bound_s = 0.0;  ///< dispatch::mission_lower_bound on the TG metric
  double robot_speed_mps = 0.0;
  std::size_t plans = 0;          ///< A* runs of all robots
  std::size_t plan_failures = 0;
  /// How many robots end in each brain mode ("idle 3, guarding 12, ...").
  std::string final_modes;
};

/// Loads the map (relative paths from the working directory) and runs the mission.
Expected<TwinResult, std::string> run_twin(const TwinConfig& config);
/// The same on a grid already in memory.
Expected<TwinResult, std::string> run_twin(const TwinConfig& config, const OccupancyGrid& grid);

}  // namespace centibots::twin
