#pragma once
// The mapper's brain, sans-IO (no radio, no world): it is handed its own copy of the growing
// map, its pose and the frontier claims it has heard, and answers with the next goal and the
// waypoints to it, or that it is done (no reachable frontier left, or its budget is spent).
// The robot_agent process feeds it from DDS/radio; the in-process explorer from the World.
#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "centibots/common/occupancy_grid.hpp"
#include "centibots/mapping/assignment.hpp"
#include "centibots/mapping/frontier.hpp"
#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping {

struct MapperParams {
  /// Pioneer 2 body disc (sim_world's pioneer2())
  double robot_radius_m = 0.25;
  /// clearance every planned path keeps from walls (inflation is measured between cell
  /// centres, so half a cell of it is eaten by the wall cell itself). Small, so that a
  /// 0.8 m office door stays open on the 0.1 m planning grid: rooms behind doors are most
  /// of a building (willow_garage, ipa_office_a).
  double clearance_margin_m = 0.1;
  /// beyond the hard clearance, paths prefer this much more: a cell closer to a wall costs
  /// up to 1 + clearance_weight times its length (a soft costmap), so robots keep to the
  /// middle of corridors and doors where there is room
  double preferred_clearance_m = 0.3;
  double clearance_weight = 3.0;
  /// planning grid edge; the map is downsampled to about this (never finer than the map)
  double planning_resolution_m = 0.1;
  /// frontiers shorter than this are ignored (sensor speckle, unreachable slivers)
  double min_frontier_length_m = 0.5;
  /// A frontier the clearance keeps the robot from (no cell of view.inflated within two
  /// planning cells of it) but that it gets near squeezing by on its body radius (the apex
  /// of an acute corner of walls) is a goal like the others, at the squeezing path's cost,
  /// when that cost is at most this (planner metres, weighted: a metre hugging a wall costs
  /// up to 1 + clearance_weight): a robot near it takes it. 0: such frontiers are goals
  /// only once no other frontier is reachable; with 6 mappers on ipa_office_a one of them
  /// then drove 40 m back for one at the end. 5 m caught none of those (mapping_bench
  /// --squeeze-reach-m: 6 mappers on ipa_office_a 311 s at 0, 5 and 10; 260 s at 20).
  double squeeze_reach_m = 20.0;
  /// goal re-chosen at least this often, as the map grows under the robot
  double replan_period_s = 6.0;
  /// a goal that stopped being a frontier is replaced no sooner than this after choosing it
  /// (the planning view lags the map by up to its rebuild period)
  double min_replan_interval_s = 2.0;
  /// goal commitment (hysteresis): at a re-plan the frontier the robot is already driving to
  /// scores this many metres more, so it is not dropped for one that is barely better (a
  /// mapper abandoning its frontier at every re-plan zig-zags between far ones)
  double goal_commitment_m = 4.0;
  /// a frontier counts as the current goal when its chosen cell is within this of it (the
  /// frontier shrinks and shifts as the robot approaches)
  double commitment_radius_m = 1.5;
  /// claims older than this are forgotten (the claimer died or moved on)
  double claim_ttl_s = 60.0;
  double waypoint_stride_m = 0.4;
  /// no frontier cell within this radius of a goal the robot reached (or could not reach)
  /// is chosen again: unknown still bordering it there is what the laser cannot resolve
  /// from there. A frontier's farther cells stay candidates (a room seen through its door).
  /// (1.5 m ended mapping early: every frontier behind a door the robot once stalled in.)
  double blacklist_radius_m = 0.6;
  /// no progress of this much in stuck_period_s while moving: the goal is dropped
  double stuck_distance_m = 0.2;
  double stuck_period_s = 12.0;
  /// a robot off the inflated free space (pressed against a wall corner) is first sent at
  /// least this far towards the free cell nearest to it: a waypoint follower counts a
  /// waypoint within its tolerance (0.15 m on a Pioneer) as reached and would steer straight
  /// for the next one, into the corner it touches, and stall there for good
  double backoff_m = 0.3;
  /// a goal given up as stuck (or unplannable) is tried again after the robot reached
  /// another goal, or before the mapper would end on it, until it was given up this often;
  /// then it is blacklisted for good (a gap the map shows open that the body cannot pass)
  int max_stuck_tries = 2;
  /// end of mapping for this robot after this much time since start; unset: no budget
  std::optional<double> time_budget_s;
  /// keyframes: a scan is sent after this much motion (or turn, or time)
  double scan_min_travel_m = 0.3;
  double scan_min_turn_rad = 0.3;
  double scan_max_interval_s = 5.0;
  /// A frontier a closer teammate claimed (FrontierClaim::cost_m) is not followed when its
  /// discounted score is negative: the robot takes a frontier nobody is closer to, or waits
  /// (kWaiting). Off by default until willow_garage is measured over more seeds: mean time
  /// of 6 mappers fell 7 % on ipa_office_a (seeds 1-6) and 17 % on the office (seeds 1-4),
  /// but on willow_garage seed 1 it rose from 780 s to 1032 s (mapping_bench
  /// --yield-to-closer-claims).
  bool yield_to_closer_claims = false;
  AssignmentParams assignment;
};

/// What every mapper plans on, built once per map update and shared by robots that plan at
/// the same moment: the downsampled map, each coarse cell's clearance, the inflated copy,
/// the per-cell path weight (>= 1, higher near walls) and the frontiers.
struct PlanningView {
  OccupancyGrid coarse;
  /// per coarse cell: metres from its map cells to the nearest obstacle cell of the map (not
  /// of `coarse`, whose walls are up to a cell thicker)
  std::vector<float> clearance_m;
  OccupancyGrid inflated;
  /// passable at the body's radius plus half a cell: where a robot squeezes by, off the
  /// clearance (MapperParams::squeeze_reach_m, and a robot the inflation closed in on)
  OccupancyGrid squeezed;
  std::vector<float> weight;
  std::vector<Frontier> frontiers;
};
PlanningView build_planning_view(const OccupancyGrid& map, const MapperParams& params);
/// `view.coarse` with every free cell whose clearance is at most `radius_m` occupied: the
/// space a disc of that radius can drive on (view.inflated is this at the hard clearance).
OccupancyGrid passable(const PlanningView& view, double radius_m);

struct MapperPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

enum class MapperStatus {
  kExploring,   ///< a goal and waypoints are set
  kNoFrontier,  ///< nothing reachable left to explore: mapping is over for this robot
  /// frontiers remain, but only ones a closer teammate is on its way to, too far to be worth
  /// following it there: the robot stays put and chooses again at its next re-plan;
  /// mapping is not over
  kWaiting,
  kBudgetSpent, ///< the time budget ran out
};

struct MapperDecision {
  MapperStatus status = MapperStatus::kNoFrontier;
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> waypoints_m;
  /// to broadcast so the other mappers discount this goal
  std::optional<FrontierClaim> claim;
};

class MapperBehaviour {
 public:
  MapperBehaviour(std::uint32_t robot_id, MapperParams params, double start_time_s = 0.0);

  /// True when a new goal should be chosen now: none yet, waypoints finished, periodic
  /// replan, the robot is stuck, or the goal is no longer a frontier on `coarse`.
  [[nodiscard]] bool needs_goal(double now_s, const MapperPose& pose, bool waypoints_done,
                                const OccupancyGrid* coarse = nullptr);
  /// Chooses the next goal (Burgard et al. 2005 utility with claims heard from others).
  MapperDecision decide(const PlanningView& view, const MapperPose& pose, double now_s,
                        const std::vector<FrontierClaim>& heard_claims);
  /// goals not chosen again: reached (by this robot or, told by teammate_reached, another),
  /// or given up as stuck max_stuck_tries times
  [[nodiscard]] std::size_t blacklist_size() const { return blacklist_.size(); }
  /// The goals this robot reached since the last call, for its teammates' teammate_reached.
  std::vector<Eigen::Vector2d> take_reached() { return std::exchange(reached_, {}); }
  /// A teammate stood at `goal_m`: the unknown still bordering it there is what a laser
  /// cannot resolve from there, so this robot does not drive there to find that out again
  /// (each mapper visiting every such spot in turn was most of the time a team of six
  /// spent after the office was mapped). Goals given up as stuck are not shared: another
  /// body, from another side, may get there.
  void teammate_reached(const Eigen::Vector2d& goal_m) { blacklist_.push_back(goal_m); }
  /// goals given up as stuck that are not chosen until the robot reaches a goal
  [[nodiscard]] std::size_t stuck_list_size() const {
    return static_cast<std::size_t>(std::count_if(stuck_list_.begin(), stuck_list_.end(),
                                                  [](const GivenUp& g) { return g.active; }));
  }

  /// Keyframe rule: whether a scan taken at this pose should be sent.
  [[nodiscard]] bool wants_scan(const MapperPose& pose, double stamp_s) const;
  /// Builds the radio message of a scan (next sequence number) and records it as sent.
  ScanMessage make_scan(const MapperPose& pose, double stamp_s, double angle_min_rad,
                        double angle_increment_rad, double max_range_m,
                        const std::vector<float>& ranges_m);

  [[nodiscard]] std::uint32_t id() const { return id_; }
  [[nodiscard]] MapperStatus status() const { return status_; }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& goal() const { return goal_; }

 private:
  bool blacklisted(const Eigen::Vector2d& p) const;
  MapperDecision choose(const PlanningView& view, const Eigen::Vector2d& p, double now_s,
                        const std::vector<FrontierClaim>& heard);
  std::uint32_t id_;
  MapperParams params_;
  double start_time_s_;
  MapperStatus status_ = MapperStatus::kExploring;
  std::optional<Eigen::Vector2d> goal_;
  /// the goal a re-plan favours (goal_commitment_m): unset once reached or given up
  std::optional<Eigen::Vector2d> committed_;
  double goal_time_s_ = -1e18;
  Eigen::Vector2d progress_pos_ = Eigen::Vector2d::Zero();
  double progress_time_s_ = 0.0;
  /// goals reached (the unknown left there cannot be seen from there) or given up as stuck
  /// max_stuck_tries times: kept for good
  std::vector<Eigen::Vector2d> blacklist_;
  /// own goals reached that take_reached has not handed out yet
  std::vector<Eigen::Vector2d> reached_;
  /// goals given up as stuck or unplannable: the cause may be where the robot was, not the
  /// goal, so these stop counting (active = false) when the robot reaches a goal, and before
  /// it would end its mapping on them (a mapper ends only when no frontier is reachable),
  /// until max_stuck_tries
  struct GivenUp {
    Eigen::Vector2d at;
    int tries = 1;
    bool active = true;
  };
  std::vector<GivenUp> stuck_list_;
  /// set when a goal was given up as stuck: the next path starts by backing straight away
  /// from the nearest wall (a disc can always move off the point it touches)
  bool escape_ = false;
  void give_up_stuck(const Eigen::Vector2d& goal);
  /// makes every stuck goal a candidate again; false when there was none
  bool retry_stuck();
  std::uint32_t next_sequence_ = 0;
  std::optional<MapperPose> last_scan_pose_;
  double last_scan_s_ = -1e18;
};

}  // namespace centibots::mapping
