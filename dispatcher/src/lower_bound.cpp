#include "centibots/dispatch/lower_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centibots::dispatch {

Expected<LowerBound, LowerBoundError> mission_lower_bound(const LowerBoundInput& in,
                                                          const TravelCost& cost) {
  if (in.robots == 0) {
    return unexpected(LowerBoundError{LowerBoundErrorCode::no_robots, "robots must be >= 1"});
  }
  if (!(in.speed_mps > 0.0)) {
    return unexpected(LowerBoundError{LowerBoundErrorCode::bad_speed, "speed_mps must be > 0"});
  }
  if (!(in.rotation_s >= 0.0)) {
    return unexpected(
        LowerBoundError{LowerBoundErrorCode::bad_rotation, "rotation_s must be >= 0"});
  }
  LowerBound lb;
  const std::size_t n = in.jobs.size();
  if (n == 0) return lb;

  // Vertex 0 is the start, vertex i+1 is job i. dist[v]: cheapest edge from the tree to v.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n + 1, kInf);
  std::vector<bool> in_tree(n + 1, false);
  double farthest_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    dist[i + 1] = cost.to_job_m(in.start_m, in.jobs[i]);
    if (!std::isfinite(dist[i + 1])) {
      return unexpected(LowerBoundError{
          LowerBoundErrorCode::unreachable,
          "job " + std::to_string(in.jobs[i].id) + " cannot be reached from the start"});
    }
    farthest_m = std::max(farthest_m, dist[i + 1]);
  }
  in_tree[0] = true;
  double mst_m = 0.0;
  for (std::size_t added = 0; added < n; ++added) {
    std::size_t next = 0;
    double best = kInf;
    for (std::size_t v = 1; v <= n; ++v) {
      if (!in_tree[v] && dist[v] < best) {
        best = dist[v];
        next = v;
      }
    }
    in_tree[next] = true;
    mst_m += best;
    for (std::size_t v = 1; v <= n; ++v) {
      if (in_tree[v]) continue;
      dist[v] = std::min(dist[v], cost.between_jobs_m(in.jobs[next - 1], in.jobs[v - 1]));
    }
  }
  const double k = static_cast<double>(in.robots);
  lb.mst_m = mst_m;
  lb.farthest_job_s = farthest_m / in.speed_mps + in.rotation_s;
  lb.mst_share_s = (mst_m / in.speed_mps + static_cast<double>(n) * in.rotation_s) / k;
  lb.bound_s = std::max(lb.farthest_job_s, lb.mst_share_s);
  return lb;
}

}  // namespace centibots::dispatch
