#pragma once
// Our strategy (beyond paper 4.1): spatially partition the jobs into one region per robot and
// let each robot work its own region, stealing from others only when its own is empty.
//
// Why it should beat closest, farthest and clustering once robots really collide:
// - closest sends every robot into the same few corridors near the start (the paper's
//   "massive traffic jam"); farthest makes every robot cross the whole building twice, and
//   the crossing paths meet in the main corridors; clustering disperses the first jobs but
//   then each robot greedily takes whatever is closest, so neighbours drift into each other's
//   areas and leave holes that someone must drive back to at the end (a long tail).
// - Partition gives every robot a disjoint region (balanced k-medoids on the travel metric,
//   so walls separate regions), so after leaving the start area robots do not share
//   corridors and no region is left without an owner. Regions are balanced by estimated time
//   (the drive to the region plus its jobs), since the makespan is the max over robots.
// - Inside its region a robot follows a planned tour (nearest neighbour + 2-opt), which
//   leaves no straggler to drive back to; then the tours' times are evened out by moving
//   jobs between regions (partition_routes.hpp), the makespan being the longest tour.
// - A robot carries its region's next jobs (JobAssignment::ahead) and works them out of
//   radio range; an owner that is silent is presumed at work along its tour (PartitionPlan::
//   stealable), so robots near the start do not steal, and do twice, what it is doing.
// - The tail is removed dynamically (dispatcher.cpp, partition_plan.hpp): a robot whose region
//   is empty steals the nearest job it is closer to than the region's owners (so idle robots
//   do not all converge on the last jobs and jam there), and a held job whose holder is still
//   far away (stuck in the crowd at the start) goes to a robot at less than half the distance.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/link_posts.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct JobCluster {
  Job medoid;  ///< the member job that minimises the travel to the others
  /// Members in the order of a planned open tour from the start (nearest neighbour, then
  /// 2-opt): the order the owner works them, so it leaves no straggler behind.
  std::vector<JobId> jobs;
  /// Where the owner stands as a radio link once its tour is done (link_posts.hpp; the walk
  /// there is part of the balanced tour time), or none.
  std::optional<Job> post;
};

struct PartitionParams {
  std::size_t max_iterations = 20;
  /// Balance regions by estimated work time, not by job count: a region far from the start
  /// costs its robot the drive there, so it gets fewer jobs (see partition_jobs).
  bool balance_by_time = true;
  /// The work at one job as an equivalent travel distance: the robots' real driving speed
  /// times the time a job takes besides the drive (stop, 360-degree sweep, start again).
  double job_cost_m = 5.0;
  /// With balance_by_time: then even out the regions' tour times by moving jobs between
  /// them (balance_routes, partition_routes.hpp), so the longest tour is as short as it gets.
  bool balance_routes = true;
  /// Link posts at the tours' ends (link_posts.hpp; PartitionPlan::link_post); off at 0 spacing.
  LinkConfig links;
  /// The route balance's iterated local search (RouteBalanceParams::kicks).
  std::size_t kicks = 300;
  /// Checked once per iteration; when it returns true the current partition is returned.
  std::function<bool()> cancel;
};

/// Balanced k-medoids: farthest-point seeding from `start` (deterministic), then Lloyd-style
/// iterations whose assignment step fills clusters greedily by travel cost up to a capacity.
/// By count, every capacity is ceil(n/k). By time, region c with approach a_c (travel from the
/// start to its medoid) gets about (T - a_c) / (job_cost_m + spacing) jobs, T chosen so the
/// capacities cover all n jobs and spacing the mean nearest-neighbour distance: every region
/// then takes about the same time T, which is what the makespan needs. Capacities yield to
/// geography: no job goes more than 2 (job_cost_m + spacing) farther than its nearest medoid.
/// k is clamped to [1, jobs.size()]. The link posts (params.links) are laid by `radio`
/// (tour_link_posts; none: by travel spacing).
std::vector<JobCluster> partition_jobs(const std::vector<Job>& jobs, std::size_t k,
                                       const Point2& start_m, const TravelCost& cost,
                                       const PartitionParams& params, const LinkModel* radio = nullptr);

}  // namespace centibots::dispatch
