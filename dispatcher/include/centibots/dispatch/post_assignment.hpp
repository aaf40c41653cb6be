#pragma once
// Protect stage (ours): which free robot takes which open guard post, all posts at once.
// The paper hands guard jobs out like any other (managed mode, 4.2: each robot that is ready
// gets one fare); it says nothing of the order. Handed out one request at a time, each robot
// taking the best post left for it, the robots still at the start (most of them when the
// search ends: the crowd there got no search job) took the posts at the far end of the
// building while the robots already out there took the ones next to them; the far posts
// were the stage's tail (the twin, 100 robots, seed 7: start-area robots sent 30 to 47 m,
// the last post held 164 s after the stage began). The stage ends when the last post is
// held, so the plan minimises the longest drive first (a bottleneck assignment) and the
// total drive among such plans (less traffic in the corridors).
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

/// A robot free to take a post now, where it is.
struct FreeRobot {
  RobotId id = 0;
  Point2 position_m;
};

/// Rows x columns travel costs in metres (+infinity: unreachable). For each row, the column it
/// is given, or none: as many rows as possible get a column of their own (a maximum matching
/// over the finite costs); among those matchings, the largest cost is the least possible, and
/// among those the sum is. Deterministic: the same input gives the same plan.
[[nodiscard]] std::vector<std::optional<std::size_t>> bottleneck_assignment(
    const std::vector<std::vector<double>>& cost_m);

/// The open guard posts planned onto the free robots (bottleneck_assignment of their travel
/// costs): (robot, post job id) pairs, in the posts' order. Posts left over (fewer robots, or
/// none that can reach them) are not in it; nor is a pair `excluded` names (a robot that gave
/// that post back a moment ago).
[[nodiscard]] std::vector<std::pair<RobotId, JobId>> plan_posts(
    const std::vector<Job>& posts, const std::vector<FreeRobot>& robots, const TravelCost& cost,
    const std::function<bool(RobotId, JobId)>& excluded = {});

}  // namespace centibots::dispatch
