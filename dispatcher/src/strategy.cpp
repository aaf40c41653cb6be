#include "centibots/dispatch/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace centibots::dispatch {

std::string_view to_string(StrategyKind kind) {
  switch (kind) {
    case StrategyKind::closest:
      return "closest";
    case StrategyKind::farthest:
      return "farthest";
    case StrategyKind::clustering:
      return "clustering";
    case StrategyKind::partition:
      return "partition";
  }
  return "unknown";
}

std::string_view to_string(ChoiceReason reason) {
  switch (reason) {
    case ChoiceReason::closest:
      return "closest";
    case ChoiceReason::farthest:
      return "farthest";
    case ChoiceReason::first_job_farthest:
      return "first_job_farthest";
    case ChoiceReason::follow_on_closest:
      return "follow_on_closest";
    case ChoiceReason::home_region:
      return "home_region";
    case ChoiceReason::stolen:
      return "stolen";
    case ChoiceReason::nearby:
      return "nearby";
    case ChoiceReason::replacement:
      return "replacement";
  }
  return "unknown";
}

namespace {

// Sort key: (group, signed cost, id). Lower groups rank first; within a group `descending`
// flips the cost so the farthest job comes first.
struct Keyed {
  RankedJob ranked;
  int group = 0;
  bool descending = false;
  std::optional<double> key;  ///< replaces the cost as the sort key (a planned tour position)
};

bool better(const Keyed& a, const Keyed& b) {
  if (a.group != b.group) return a.group < b.group;
  const double ka = a.key ? *a.key : (a.descending ? -a.ranked.cost_m : a.ranked.cost_m);
  const double kb = b.key ? *b.key : (b.descending ? -b.ranked.cost_m : b.ranked.cost_m);
  if (ka != kb) return ka < kb;
  return a.ranked.job < b.ranked.job;
}

}  // namespace

std::vector<RankedJob> rank_jobs(const PreferenceInput& robot, const std::vector<Job>& open,
                                 const PreferenceParams& params, const TravelCost& cost) {
  std::unordered_map<JobId, std::size_t> home;  // job -> position in the planned tour
  for (std::size_t i = 0; i < robot.home_jobs.size(); ++i) home.emplace(robot.home_jobs[i], i);
  const bool first_job = robot.jobs_done == 0;
  std::unordered_map<JobId, bool> may_steal;
  if (robot.stealable) {
    for (JobId id : *robot.stealable) may_steal.emplace(id, true);
  }
  std::vector<Keyed> keyed;
  keyed.reserve(open.size());
  for (const Job& job : open) {
    const double c = cost.to_job_m(robot.position_m, job);
    if (!std::isfinite(c)) continue;
    // One-way range check: a robot that cannot reach a job with its charge must not bid on it.
    if (params.full_charge_range_m && c > robot.battery * *params.full_charge_range_m) continue;
    Keyed k;
    k.ranked.job = job.id;
    k.ranked.cost_m = c;
    switch (params.strategy) {
      case StrategyKind::closest:
        k.ranked.reason = ChoiceReason::closest;
        break;
      case StrategyKind::farthest:
        k.ranked.reason = ChoiceReason::farthest;
        k.descending = true;
        break;
      case StrategyKind::clustering:
        // Paper 4.1: disperse the group with a far first job, then stay local.
        k.ranked.reason =
            first_job ? ChoiceReason::first_job_farthest : ChoiceReason::follow_on_closest;
        k.descending = first_job;
        break;
      case StrategyKind::partition:
        // Own region in the order of its planned tour (home_jobs order), then steal the
        // nearest job of another region once the own one is empty.
        if (auto it = home.find(job.id); it != home.end()) {
          k.key = static_cast<double>(it->second);
          k.ranked.reason = ChoiceReason::home_region;
        } else {
          if (robot.stealable && job.kind != JobKind::replace && !may_steal.contains(job.id)) {
            continue;
          }
          k.group = 1;
          k.ranked.reason = ChoiceReason::stolen;
        }
        break;
    }
    if (job.kind == JobKind::replace) {
      // A post about to lose its guard is more urgent than any other job.
      k.group = -1;
      k.descending = false;
      k.key.reset();
      k.ranked.reason = ChoiceReason::replacement;
    }
    keyed.push_back(k);
  }
  std::sort(keyed.begin(), keyed.end(), better);
  if (params.max_ranked && keyed.size() > *params.max_ranked) keyed.resize(*params.max_ranked);
  std::vector<RankedJob> out;
  out.reserve(keyed.size());
  for (const auto& k : keyed) out.push_back(k.ranked);
  return out;
}

std::optional<RankedJob> choose_job(const PreferenceInput& robot, const std::vector<Job>& open,
                                    const PreferenceParams& params, const TravelCost& cost) {
  PreferenceParams one = params;
  one.max_ranked = 1;
  auto ranked = rank_jobs(robot, open, one, cost);
  if (ranked.empty()) return std::nullopt;
  return ranked.front();
}

std::optional<RankedJob> pick_nearby_job(const Point2& position_m,
                                         const std::vector<Job>& known_open, double radius_m,
                                         const TravelCost& cost) {
  std::optional<RankedJob> best;
  for (const Job& job : known_open) {
    const double c = cost.to_job_m(position_m, job);
    if (!std::isfinite(c) || c > radius_m) continue;
    if (!best || c < best->cost_m || (c == best->cost_m && job.id < best->job)) {
      best = RankedJob{job.id, c, ChoiceReason::nearby};
    }
  }
  return best;
}

}  // namespace centibots::dispatch
