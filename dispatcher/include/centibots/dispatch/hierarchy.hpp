#pragma once
// Hierarchical dispatching, commander side (paper 4.2): "the human commander assigns a set of
// jobs to each team and the teams' dispatchers distribute those tasks". The split is spatial
// (one region per team, so a team's robots stay in one part of the building) and the ledger
// remembers it, so that when a team's dispatcher dies its unfinished jobs go to the others
// and none is lost (the dead dispatcher cannot hand anything over itself).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "centibots/dispatch/job.hpp"
#include "centibots/dispatch/partition.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct TeamJobs {
  TeamId team = 0;
  std::vector<Job> jobs;  ///< job.team set to `team`
  /// The robots that prefer this team (robots_preferring; it may be 0): the dispatcher plans
  /// its regions for that many from the first request (Dispatcher::expect_robots). None: not
  /// known (a dead team's jobs handed over, TeamLedger::team_died).
  std::optional<std::size_t> robots;
};

/// The team a robot prefers (paper 4.2: a robot registers with several dispatchers, one of
/// them preferred): robots are dealt to the teams round-robin by id, so each gets a share.
TeamId preferred_team(std::uint32_t robot, const std::vector<TeamId>& teams);
/// How many of the robots 0 .. robots - 1 prefer `team` (0 when it is not among `teams`).
std::size_t robots_preferring(TeamId team, std::size_t robots, const std::vector<TeamId>& teams);

/// Spatial split: balanced k-medoids with one region per team, regions given to teams in
/// the order listed. Every job lands in exactly one team.
std::vector<TeamJobs> split_jobs_among_teams(const std::vector<Job>& jobs,
                                             const std::vector<TeamId>& teams,
                                             const Point2& start_m, const TravelCost& cost,
                                             const PartitionParams& params = {});

class TeamLedger {
 public:
  /// Splits `jobs` among `teams` and remembers who got what; returns the split to send.
  std::vector<TeamJobs> split(const std::vector<Job>& jobs, const std::vector<TeamId>& teams,
                              const Point2& start_m, const TravelCost& cost,
                              const PartitionParams& params = {});
  /// A completion the commander heard of (forwarded by a dispatcher or overheard).
  void record_completion(JobId job);
  /// The team's dispatcher is gone: its unfinished jobs are moved, each to the live team
  /// whose region centre is nearest. Returns what each live team must now add. When no team
  /// is left alive the jobs stay with the dead team and nothing is returned.
  std::vector<TeamJobs> team_died(TeamId team, const TravelCost& cost);
  /// Jobs of the team not known to be done (ascending ids).
  [[nodiscard]] std::vector<Job> unfinished(TeamId team) const;
  [[nodiscard]] std::vector<TeamId> live_teams() const;
  [[nodiscard]] std::size_t done_count() const { return done_.size(); }
  [[nodiscard]] std::size_t job_count() const { return team_of_.size(); }
  [[nodiscard]] std::optional<TeamId> team_of(JobId job) const;

 private:
  std::map<JobId, Job> jobs_;
  std::map<JobId, TeamId> team_of_;
  std::map<TeamId, Job> centre_;  ///< each team's region medoid
  std::set<TeamId> dead_;
  std::set<JobId> done_;
};

}  // namespace centibots::dispatch
