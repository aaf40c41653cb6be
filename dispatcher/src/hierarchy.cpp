#include "centibots/dispatch/hierarchy.hpp"

#include <cmath>
#include <limits>

namespace centibots::dispatch {

namespace {

std::vector<TeamJobs> split_by(const std::vector<Job>& jobs, const std::vector<TeamId>& teams,
                               const std::vector<JobCluster>& clusters) {
  std::vector<TeamJobs> out;
  for (TeamId t : teams) out.push_back(TeamJobs{t, {}, std::nullopt});
  std::map<JobId, const Job*> by_id;
  for (const Job& j : jobs) by_id[j.id] = &j;
  for (std::size_t c = 0; c < clusters.size() && c < teams.size(); ++c) {
    for (JobId id : clusters[c].jobs) {
      Job j = *by_id.at(id);
      j.team = teams[c];
      out[c].jobs.push_back(j);
    }
  }
  return out;
}

}  // namespace

TeamId preferred_team(std::uint32_t robot, const std::vector<TeamId>& teams) {
  return teams.empty() ? TeamId{0} : teams[robot % teams.size()];
}

std::size_t robots_preferring(TeamId team, std::size_t robots, const std::vector<TeamId>& teams) {
  std::size_t n = 0;
  for (std::size_t r = 0; r < robots && !teams.empty(); ++r) {
    n += preferred_team(static_cast<std::uint32_t>(r), teams) == team ? 1 : 0;
  }
  return n;
}

std::vector<TeamJobs> split_jobs_among_teams(const std::vector<Job>& jobs,
                                             const std::vector<TeamId>& teams,
                                             const Point2& start_m, const TravelCost& cost,
                                             const PartitionParams& params) {
  if (teams.empty()) return {};
  return split_by(jobs, teams, partition_jobs(jobs, teams.size(), start_m, cost, params));
}

std::vector<TeamJobs> TeamLedger::split(const std::vector<Job>& jobs,
                                        const std::vector<TeamId>& teams, const Point2& start_m,
                                        const TravelCost& cost, const PartitionParams& params) {
  if (teams.empty()) return {};
  const auto clusters = partition_jobs(jobs, teams.size(), start_m, cost, params);
  auto out = split_by(jobs, teams, clusters);
  for (std::size_t c = 0; c < teams.size(); ++c) {
    if (c < clusters.size()) {
      centre_[teams[c]] = clusters[c].medoid;
    } else {
      // More teams than jobs: an empty team still needs a centre for hand-overs.
      Job anchor;
      anchor.position_m = start_m;
      centre_[teams[c]] = anchor;
    }
  }
  for (const auto& tj : out) {
    for (const Job& j : tj.jobs) {
      jobs_[j.id] = j;
      team_of_[j.id] = tj.team;
    }
  }
  return out;
}

void TeamLedger::record_completion(JobId job) {
  if (team_of_.contains(job)) done_.insert(job);
}

std::vector<Job> TeamLedger::unfinished(TeamId team) const {
  std::vector<Job> out;
  for (const auto& [id, t] : team_of_) {
    if (t == team && !done_.contains(id)) out.push_back(jobs_.at(id));
  }
  return out;
}

std::vector<TeamId> TeamLedger::live_teams() const {
  std::vector<TeamId> out;
  for (const auto& [t, c] : centre_) {
    if (!dead_.contains(t)) out.push_back(t);
  }
  return out;
}

std::optional<TeamId> TeamLedger::team_of(JobId job) const {
  auto it = team_of_.find(job);
  if (it == team_of_.end()) return std::nullopt;
  return it->second;
}

std::vector<TeamJobs> TeamLedger::team_died(TeamId team, const TravelCost& cost) {
  dead_.insert(team);
  const auto live = live_teams();
  if (live.empty()) return {};
  std::map<TeamId, TeamJobs> moved;
  for (Job j : unfinished(team)) {
    TeamId best = live.front();
    double best_c = std::numeric_limits<double>::infinity();
    for (TeamId t : live) {
      const double c = cost.between_jobs_m(centre_.at(t), j);
      if (c < best_c) {
        best_c = c;
        best = t;
      }
    }
    j.team = best;
    jobs_[j.id] = j;
    team_of_[j.id] = best;
    auto& tj = moved[best];
    tj.team = best;
    tj.jobs.push_back(j);
  }
  std::vector<TeamJobs> out;
  for (auto& [t, tj] : moved) out.push_back(std::move(tj));
  return out;
}

}  // namespace centibots::dispatch
