#include "centibots/dispatch/partition_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace centibots::dispatch {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
double finite(double c) { return std::isfinite(c) ? c : std::numeric_limits<double>::max(); }

}  // namespace

void PartitionPlan::build(const std::vector<Job>& jobs, std::size_t k, const Point2& start_m,
                          const TravelCost& cost, const PartitionParams& params,
                          const std::function<std::optional<Point2>(RobotId)>& where) {
  std::vector<std::pair<RobotId, Point2>> previous;
  if (where) {
    for (const auto& [robot, c] : home_) {
      if (auto at = where(robot)) previous.emplace_back(robot, *at);
    }
  }
  clusters_ = partition_jobs(jobs, k, start_m, cost, params);
  owners_.assign(clusters_.size(), 0);
  home_.clear();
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

void PartitionPlan::add_job(const Job& job, const TravelCost& cost) {
  if (region_of_.contains(job.id)) return;
  jobs_[job.id] = job;
  if (clusters_.empty()) {
    clusters_.push_back(JobCluster{job, {job.id}});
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
  double pick_far = -1.0;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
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
    const std::function<std::optional<Point2>(RobotId)>& where, const TravelCost& cost) const {
  const auto mine = home_.find(robot);
  std::vector<std::vector<Point2>> owner_at(clusters_.size());
  for (const auto& [other, c] : home_) {
    if (other == robot) continue;
    if (auto at = where ? where(other) : std::nullopt) owner_at[c].push_back(*at);
  }
  std::map<JobId, const Job*> open_by_id;
  for (const Job& j : open) open_by_id[j.id] = &j;
  // When would the owners reach each open job of their region, working along its tour?
  // (travel-equivalent metres; several owners share the tour.)
  std::map<JobId, double> owner_eta_m;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    if (owner_at[c].empty() || (mine != home_.end() && mine->second == c)) continue;
    const Job* prev = nullptr;
    double eta = 0.0;
    for (JobId id : clusters_[c].jobs) {
      auto it = open_by_id.find(id);
      if (it == open_by_id.end()) continue;
      const Job& j = *it->second;
      if (prev == nullptr) {
        eta = kInf;
        for (const Point2& at : owner_at[c]) eta = std::min(eta, finite(cost.to_job_m(at, j)));
      } else {
        eta += (job_cost_m_ + finite(cost.between_jobs_m(*prev, j))) /
               static_cast<double>(owner_at[c].size());
      }
      owner_eta_m[id] = eta;
      prev = &j;
    }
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

void PartitionPlan::release(RobotId robot) {
  auto it = home_.find(robot);
  if (it == home_.end()) return;
  if (it->second < owners_.size() && owners_[it->second] > 0) --owners_[it->second];
  home_.erase(it);
}

}  // namespace centibots::dispatch
