#pragma once
// A lower bound on the search completion time, the yardstick of the mission benchmark.
// Every robot starts at `start`; a job costs its travel plus one 360-degree rotation.
//  (a) some robot must reach the farthest job and rotate there;
//  (b) the union of the robots' paths is a connected graph over start and all jobs, so its
//      length is at least the minimum spanning tree's; split over k robots, together with all
//      the rotations, the busiest robot works at least (MST / speed + n * rotation) / k.
// The bound is the larger of the two.
#include <cstddef>
#include <string>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct LowerBoundInput {
  Point2 start_m;
  std::vector<Job> jobs;
  std::size_t robots = 1;
  double speed_mps = 0.5;
  double rotation_s = 10.0;  ///< time of one 360-degree camera turn at a job
};

struct LowerBound {
  double farthest_job_s = 0.0;  ///< (a)
  double mst_share_s = 0.0;     ///< (b)
  double mst_m = 0.0;
  double bound_s = 0.0;  ///< max of (a) and (b)
};

enum class LowerBoundErrorCode : std::uint8_t { no_robots, bad_speed, bad_rotation, unreachable };
struct LowerBoundError {
  LowerBoundErrorCode code = LowerBoundErrorCode::no_robots;
  std::string message;
};

/// Prim's algorithm on the complete graph over start and jobs with the oracle's costs
/// (O(n^2) oracle calls). No jobs: a bound of zero.
Expected<LowerBound, LowerBoundError> mission_lower_bound(const LowerBoundInput& input,
                                                          const TravelCost& cost);

}  // namespace centibots::dispatch
