#pragma once
// Our partition strategy's second step: balance the regions' tours by their time, not by their
// shape. partition_jobs (partition.hpp) cuts the building into compact regions; their times
// still differ by a lot (a region far from the start costs its robot the drive there, one
// in a corridor has long legs), and the mission ends with the longest. This is a min-max
// local search over open routes from the start (the multiple travelling salesmen problem
// with the makespan as objective): move a job to another route, swap two jobs, or exchange
// the tails of two routes whenever that lowers the longer of the two routes involved, and
// keep every route's order short with 2-opt. A pure descent stops in a local optimum (the
// 20-robot office: longest tour 104 m against a mean of 94 m), so an iterated local search
// follows: kick the best solution (a job of a long route to where it costs least, even if
// that is longer), descend again, keep the result if the makespan (then the total) is lower.
// The costs are the real time model in travel-equivalent metres: the travel of the route
// plus job_cost_m per job (the stop, the 360-degree camera sweep and the start again, at the
// robots' real driving speed).
//
// A route may end at a link post (link_posts.hpp): a job's place where its robot stands as a
// radio link once its jobs are done. The walk there counts in the route's time (no sweep), so
// the balance plans the posts' walks with the tours instead of adding them on top.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct RouteBalanceParams {
  double job_cost_m = 5.0;  ///< the work at one job as an equivalent travel distance
  std::size_t max_rounds = 200;  ///< passes over all moves in one descent
  /// Iterated local search: kicks of the best solution, each followed by a descent. 0: the
  /// descent alone.
  std::size_t kicks = 300;
  /// ... and at most this many times the work of the first descent (a deterministic bound
  /// on the time: few long routes cost far more per kick than many short ones).
  double effort = 60.0;
  std::uint64_t seed = 1;  ///< the kicks' random choices (deterministic)
  std::function<bool()> cancel;  ///< checked once per pass and once per kick
};

/// Each route's link post: an index into `jobs` (the post stands on that job's place) or none.
using RoutePosts = std::vector<std::optional<std::size_t>>;

/// The time of an open route from `start_m` through `route` (indices into `jobs`), in
/// travel-equivalent metres: travel plus job_cost_m per job, plus the walk from its last job
/// to `post` when it has one.
double route_cost_m(const std::vector<Job>& jobs, const std::vector<std::size_t>& route,
                    const Point2& start_m, const TravelCost& cost, double job_cost_m,
                    std::optional<std::size_t> post = std::nullopt);

/// Improves `routes` (indices into `jobs`; every job in exactly one) so that the longest
/// route is as short as the moves find: it never gets longer, no job is lost or duplicated,
/// no route that had jobs is emptied. With `posts` (one entry per route), a post belongs to a
/// route's end: it may pass to another route (with a tail, or by exchange), none is lost or
/// duplicated, and the walks to them count. Deterministic.
std::vector<std::vector<std::size_t>> balance_routes(
    const std::vector<Job>& jobs, std::vector<std::vector<std::size_t>> routes,
    const Point2& start_m, const TravelCost& cost, const RouteBalanceParams& params,
    RoutePosts* posts = nullptr);

}  // namespace centibots::dispatch
