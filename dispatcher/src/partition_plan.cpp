#include "centibots/dispatch/partition_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace centibots::dispatch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
double finite(double c) { return std::isfinite(c) ? c : std::numeric_limits<double>::max(); }

}  // namespace

void PartitionPlan::build(const std::vector<Job>& jobs, std::size_t k, const Point2& start_m,
                          const TravelCost& cost, const PartitionParams& params,
                          const std::function<std::optional<Point2>(RobotId)>& where,
                          const LinkModel* radio) {
  std::vector<std::pair<RobotId, Point2>> previous;
  if (where) {
    for (const auto& [robot, c] : home_) {
      if (auto at = where(robot)) previous.emplace_back(robot, *at);
    }
  }
  clusters_ = partition_jobs(jobs, k, start_m, cost, params, radio);
  owners_.assign(clusters_.size(), 0);
  home_.clear();
  away_.clear();
  jobs_.clear();
  region_of_.clear();
  for (const Job& j : jobs) jobs_[j.id] = j;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    for (JobId id : clusters_[c].jobs) region_of_[id] = c;
  }
  start_m_ = start_m;
  requested_ = k;
  job_cost_m_ = params.job_cost_m;
  std::vector<std::tuple<double, RobotId, std::size_t>> pairs;
  for (const auto& [robot, at] : previous) {
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      pairs.emplace_back(finite(cost.to_job_m(at, clusters_[c].medoid)), robot, c);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d_m, robot, c] : pairs) {
    if (home_.contains(robot) || owners_[c] != 0) continue;
    home_[robot] = c;
    ++owners_[c];
  }
}

std::optional<Point2> PartitionPlan::link_post(RobotId robot) const {
  const auto it = home_.find(robot);
  if (it == home_.end() || it->second >= clusters_.size() || !clusters_[it->second].post) return std::nullopt;
  return clusters_[it->second].post->position_m;
}

void PartitionPlan::add_job(const Job& job, const TravelCost& cost) {
  if (region_of_.contains(job.id)) return;
  jobs_[job.id] = job;
  if (clusters_.empty()) {
    clusters_.push_back(JobCluster{job, {job.id}, std::nullopt});
    owners_.push_back(0);
    region_of_[job.id] = 0;
    return;
  }
  std::size_t best = 0;
  double best_c = kInf;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const double d = finite(cost.between_jobs_m(clusters_[c].medoid, job));
    if (d < best_c) {
      best_c = d;
      best = c;
    }
  }
  // Cheapest insertion into the region's planned tour (the end counts as a free edge).
  auto& tour = clusters_[best].jobs;
  std::size_t at = tour.size();
  double at_c = tour.empty() ? 0.0 : finite(cost.between_jobs_m(jobs_.at(tour.back()), job));
  for (std::size_t i = 0; i < tour.size(); ++i) {
    const double before =
        i == 0 ? finite(cost.to_job_m(start_m_, jobs_.at(tour[0])))
               : finite(cost.between_jobs_m(jobs_.at(tour[i - 1]), jobs_.at(tour[i])));
    const double via = (i == 0 ? finite(cost.to_job_m(start_m_, job))
                               : finite(cost.between_jobs_m(jobs_.at(tour[i - 1]), job))) +
                       finite(cost.between_jobs_m(job, jobs_.at(tour[i])));
    if (via - before < at_c) {
      at_c = via - before;
      at = i;
    }
  }
  tour.insert(tour.begin() + static_cast<std::ptrdiff_t>(at), job.id);
  region_of_[job.id] = best;
}

std::size_t PartitionPlan::home_of(RobotId robot, const std::function<bool(JobId)>& is_open,
                                   const TravelCost& cost) {
  if (auto it = home_.find(robot); it != home_.end()) return it->second;
  std::optional<std::size_t> pick;
  if (auto it = away_.find(robot); it != away_.end()) {
    if (it->second < owners_.size() && owners_[it->second] == 0) pick = it->second;
    away_.erase(it);
  }
  const bool returning = pick.has_value();
  double pick_far = -1.0;
  for (std::size_t c = 0; c < clusters_.size() && !returning; ++c) {
    if (owners_[c] != 0) continue;
    const double far = finite(cost.to_job_m(start_m_, clusters_[c].medoid));
    if (far > pick_far) {
      pick_far = far;
      pick = c;
    }
  }
  if (!pick) {
    double best_load = -1.0;
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const auto open = static_cast<double>(
          std::count_if(clusters_[c].jobs.begin(), clusters_[c].jobs.end(), is_open));
      const double load = open / static_cast<double>(owners_[c] + 1);
      if (load > best_load) {
        best_load = load;
        pick = c;
      }
    }
  }
  const std::size_t c = pick.value_or(0);
  if (c < owners_.size()) ++owners_[c];
  home_[robot] = c;
  return c;
}

std::vector<JobId> PartitionPlan::home_jobs(RobotId robot,
                                            const std::function<bool(JobId)>& is_open,
                                            const TravelCost& cost) {
  if (clusters_.empty()) return {};
  const std::size_t c = home_of(robot, is_open, cost);
  std::vector<JobId> out;
  for (JobId id : clusters_[c].jobs) {
    if (is_open(id)) out.push_back(id);
  }
  return out;
}

std::vector<JobId> PartitionPlan::stealable(
    RobotId robot, const Point2& from_m, const std::vector<Job>& open,
    const std::function<std::optional<OwnerState>(RobotId)>& where, const TravelCost& cost,
    double overdue_grace_m) const {
  const auto mine = home_.find(robot);
  std::vector<std::vector<OwnerState>> owner_at(clusters_.size());
  auto locate = [&](RobotId other, std::size_t c) {
    if (other == robot || c >= clusters_.size()) return;
    if (auto at = where ? where(other) : std::nullopt) owner_at[c].push_back(*at);
  };
  for (const auto& [other, c] : home_) locate(other, c);
  // A released robot (silent) still works its region unless somebody took it over.
  for (const auto& [other, c] : away_) {
    if (c < owners_.size() && owners_[c] == 0) locate(other, c);
  }
  std::map<JobId, const Job*> open_by_id;
  for (const Job& j : open) open_by_id[j.id] = &j;
  // When would the owners reach each open job of their region, working along its tour?
  // (travel-equivalent metres from now; several owners share the tour.)
  std::map<JobId, double> owner_eta_m;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    if (owner_at[c].empty() || (mine != home_.end() && mine->second == c)) continue;
    const Job* prev = nullptr;
    double eta = 0.0;
    double worked = kInf;
    std::vector<std::pair<JobId, double>> etas;
    for (JobId id : clusters_[c].jobs) {
      auto it = open_by_id.find(id);
      if (it == open_by_id.end()) continue;
      const Job& j = *it->second;
      if (prev == nullptr) {
        eta = kInf;
        for (const OwnerState& o : owner_at[c]) {
          const double e = finite(cost.to_job_m(o.at_m, j)) - o.worked_m;
          if (e < eta) eta = e, worked = o.worked_m;
        }
      } else {
        eta += (job_cost_m_ + finite(cost.between_jobs_m(*prev, j))) /
               static_cast<double>(owner_at[c].size());
      }
      etas.emplace_back(id, eta);
      prev = &j;
    }
    if (etas.empty()) continue;
    // Overdue: the owner should have been back to report its whole tour long ago.
    const double report_m = eta + job_cost_m_ + finite(cost.to_job_m(start_m_, *prev));
    if (worked > 0.0 && report_m + overdue_grace_m < 0.0) continue;
    for (const auto& [id, e] : etas) owner_eta_m[id] = e;
  }
  std::vector<JobId> out;
  for (const Job& j : open) {
    auto r = region_of_.find(j.id);
    if (r == region_of_.end()) {
      out.push_back(j.id);  // not in any region: free for all
      continue;
    }
    if (mine != home_.end() && r->second == mine->second) continue;  // own, not stolen
    auto eta = owner_eta_m.find(j.id);
    if (eta == owner_eta_m.end() || cost.to_job_m(from_m, j) < eta->second) out.push_back(j.id);
  }
  return out;
}

std::optional<std::size_t> PartitionPlan::region_of(JobId job) const {
  auto it = region_of_.find(job);
  if (it == region_of_.end()) return std::nullopt;
  return it->second;
}

void PartitionPlan::free_job(JobId job) {
  const auto it = region_of_.find(job);
  if (it == region_of_.end()) return;
  if (it->second < clusters_.size()) std::erase(clusters_[it->second].jobs, job);
  region_of_.erase(it);
}

std::vector<RobotId> PartitionPlan::owners_of(std::size_t c, bool with_released) const {
  std::vector<RobotId> out;
  for (const auto& [robot, region] : home_) {
    if (region == c) out.push_back(robot);
  }
  if (with_released && c < owners_.size() && owners_[c] == 0) {
    for (const auto& [robot, region] : away_) {
      if (region == c) out.push_back(robot);
    }
  }
  return out;
}

void PartitionPlan::release(RobotId robot) {
  auto it = home_.find(robot);
  if (it == home_.end()) return;
  if (it->second < owners_.size() && owners_[it->second] > 0) --owners_[it->second];
  away_[robot] = it->second;
  home_.erase(it);
}

}  // namespace centibots::dispatch
