#pragma once
// Typed configuration of a team dispatcher and of the robot-side dispatcher chooser
// (STYLE.md: defaults as member initializers, one validation function reporting every error
// with its key path, e.g. "dispatcher.auction.timeout_s: must be > 0, got -1").
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "centibots/common/config.hpp"
#include "centibots/common/expected.hpp"
#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/link_posts.hpp"
#include "centibots/dispatch/strategy.hpp"

namespace centibots::dispatch {

enum class DispatchMode : std::uint8_t {
  managed,             ///< robot reports position and battery, gets one job (paper 4)
  auction,             ///< robot fetches the open jobs and bids its ranked list (paper 4)
  auction_as_managed,  ///< dispatcher ranks on the robot's behalf from overheard status (4.2)
};
std::string_view to_string(DispatchMode mode);

struct AuctionConfig {
  /// A round closes this long after it opened even if some bidders never answered.
  double timeout_s = 2.0;
  /// Longest bid a robot sends; unset: the whole ranking.
  std::optional<int> max_bid_jobs;
};

struct NearbyConfig {
  bool enabled = true;
  /// Jobs within this travel distance of a robot's job are offered for later claims.
  double radius_m = 6.0;
  /// At most this many nearby jobs ride along with an assignment.
  int max_jobs = 4;
};

struct PartitionConfig {
  int max_iterations = 20;
  /// Number of regions; unset: one per robot asking this dispatcher for work, rebuilt as
  /// their number grows (at most once per rebuild_interval_s unless it grew by a quarter).
  std::optional<int> regions;
  double rebuild_interval_s = 1.0;
  /// With each assignment go this many next jobs of the robot's region (JobAssignment::ahead);
  /// 0 turns it off. Enough for a whole region's tour: a robot works out of radio range, and
  /// the jobs beyond the ones it carries wait until it is back in range and then cost it a
  /// second trip out (issue 5's bench, 20 robots, regions of up to ~10 jobs: 6 left that tail).
  int ahead_jobs = 16;
  /// The robots' real average driving speed (corners, doors and accelerations included), for
  /// how far a robot out of radio range has presumably worked through its region.
  double speed_mps = 0.6;
  /// The time model of the regions' tours: one job (stop, 360-degree sweep at the camera's
  /// rate, start again) as an equivalent travel distance. The sweep turns 2 pi less the
  /// camera's view at 1 rad/s (~5 s), stopping and starting again cost ~2 s more: ~7 s at the
  /// robots' 0.75 m/s top speed, 5.5 m. Measured (the twin, 20 robots, managed, congestion off,
  /// seeds 1-112): 5.5 m 137.0 s against 138.8 s with 5.0; congestion on (28 seeds) 159.7
  /// against 160.4; 100 robots (28 seeds) search 147.4 against 147.6, whole mission 227.9
  /// against 228.6; 20 robots auction 142.5 against 141.6 (28 seeds).
  double job_cost_m = 5.5;
  /// Kicks of the tours' iterated local search (partition_routes.hpp); 0: a descent only.
  int kicks = 300;
  /// Link posts at the ends of the regions' tours (link_posts.hpp); spacing_m 0: none.
  LinkConfig links;
  /// A robot standing on its region's link post is not given the jobs of a region whose
  /// owner has been silent this long (at work out of reach, its reports to come through that
  /// post), nor jobs re-queued from a silent robot within requeue_after_s: leaving for them,
  /// the link cut the whole team off from the base (the twin, 20 robots, seed 56 with
  /// job_cost_m 5.5: every job done at 139 s, heard at 173 s). A dead owner's jobs still go
  /// to robots off the posts, and to this one once it leaves its post (the brain's
  /// link_post_hold_s). 0 turns it off.
  double link_holds_for_silent_owner_after_s = 5.0;
};

struct ProtectConfig {
  bool enabled = false;
  /// A guard whose charge falls below this is replaced (paper: replace(agent1, agent2)).
  double replace_below_battery = 0.25;
  /// A guard not heard from for this long is presumed dead and replaced.
  double guard_silent_after_s = 10.0;
  /// A guard known alive only from news carried back by the guard it relieved (its post is
  /// beyond the base's radio reach: dispatch::PostHandover) is presumed alive this long after
  /// that news instead. Silence is all such a post ever gives: taken for death after
  /// guard_silent_after_s, it would send a replacement every guard_silent_after_s, each
  /// relieving the last, a rotation without end. A guard that dies there is still replaced,
  /// this long after the news at the latest (the replacement holds the post on arrival),
  /// once no post is left without a guard (spare robots go there first).
  double out_of_reach_recheck_s = 600.0;
  /// The open guard posts go to the free robots all at once, planned together
  /// (post_assignment.hpp; ours): a robot counts as free when its last status, heard at most
  /// this long ago, said idle (statuses come every second, paper 4.2). Older, it may have
  /// moved out of reach since, and an assignment it never hears holds its post for nothing.
  double plan_heard_within_s = 5.0;
};

struct DispatcherConfig {
  TeamId team = 0;
  DispatchMode mode = DispatchMode::managed;
  StrategyKind strategy = StrategyKind::clustering;
  /// Where the robots start (the command center); the far/near reference of strategies.
  Point2 start_m;
  /// Jobs of a robot not heard from for this long go back in the queue (paper 4.2).
  double requeue_after_s = 30.0;
  /// A held job that its holder's own status has not named for this long goes back in the
  /// queue too: the robot is heard, but dropped the job without a word reaching us (a lost
  /// JobAbandoned, an assignment it never acted on).
  double reclaim_unclaimed_after_s = 15.0;
  /// Distance a full charge drives; unset: battery does not limit the ranking.
  std::optional<double> full_charge_range_m;
  AuctionConfig auction;
  NearbyConfig nearby;
  PartitionConfig partition;
  ProtectConfig protect;
};

/// Robot side: how a robot picks among its dispatchers (hierarchical dispatching, 4.2).
struct ChooserConfig {
  /// No answer from a dispatcher within this long: it is unreachable for now.
  double answer_timeout_s = 3.0;
  /// An unreachable dispatcher is tried again after this long.
  double retry_unreachable_after_s = 20.0;
  /// A dispatcher that said "no jobs" is tried again after this long (it may get a hand-over).
  double retry_empty_after_s = 10.0;
};

/// Reads the mapping at `path` (e.g. "dispatcher"); errors go to `errors` with key paths.
DispatcherConfig read_dispatcher_config(const YAML::Node& node, const std::string& path,
                                        ConfigErrors& errors);
void validate(const DispatcherConfig& config, const std::string& path, ConfigErrors& errors);

ChooserConfig read_chooser_config(const YAML::Node& node, const std::string& path,
                                  ConfigErrors& errors);
void validate(const ChooserConfig& config, const std::string& path, ConfigErrors& errors);

/// Reads and validates the `key` subtree (default "dispatcher") of a YAML file; every error
/// is prefixed with the file name.
Expected<DispatcherConfig, ConfigErrors> load_dispatcher_config(
    const std::string& file, const std::string& key = "dispatcher");

}  // namespace centibots::dispatch
