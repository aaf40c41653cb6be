#pragma once
// Our partition strategy's second step: balance the regions' tours by their time, not by their
// shape. partition_jobs (partition.hpp) cuts the building into compact regions; their times
// still differ by a lot (a region far from the start costs its robot the drive there, one
// in a corridor has long legs), and the mission ends with the longest. This is a min-max
// local search over open routes from the start (the multiple travelling salesmen problem
// with the makespan as objective): move a job to another route, swap two jobs, or exchange
// the tails of two routes whenever that lowers the longer of the two routes involved, and
// keep every route's order short with 2-opt. The costs are the real time model in
// travel-equivalent metres: the travel of the route plus job_cost_m per job (the stop, the
// 360-degree camera sweep and the start again, at the robots' real driving speed).
#include <cstddef>
#include <functional>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct RouteBalanceParams {
  double job_cost_m = 5.0;  ///< the work at one job as an equivalent travel distance
  std::size_t max_rounds = 200;  ///< passes over all moves; each pass must lower some route
  std::function<bool()> cancel;  ///< checked once per pass
};

/// The time of an open route from `start_m` through `route` (indices into `jobs`), in
/// travel-equivalent metres: travel plus job_cost_m per job.
double route_cost_m(const std::vector<Job>& jobs, const std::vector<std::size_t>& route,
                    const Point2& start_m, const TravelCost& cost, double job_cost_m);

/// Improves `routes` (indices into `jobs`; every job in exactly one) so that the longest
/// route is as short as the moves find: it never gets longer, no job is lost or duplicated,
/// no route that had jobs is emptied. Deterministic.
std::vector<std::vector<std::size_t>> balance_routes(
    const std::vector<Job>& jobs, std::vector<std::vector<std::size_t>> routes,
    const Point2& start_m, const TravelCost& cost, const RouteBalanceParams& params);

}  // namespace centibots::dispatch
