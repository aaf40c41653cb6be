#pragma once
// Protect stage: who occupies each guard post, and when a post needs a replacement.
// Paper section 3/4: robots low on battery are replaced, replace(agent1, agent2); a guard
// that dies is replaced the same way. The replacement is an ordinary job of kind `replace`
// at the post, which the dispatcher hands to an idle robot; when it completes, the old guard
// is relieved and the newcomer holds the post.
// Posts beyond the base's radio reach (ours): their guards are never heard. The newcomer
// relieves the old guard on the spot (robot::PostRelief), and the old guard carries the news
// back (PostHandover, handed_over()): the roster learns who holds the post from it, and such
// a post known to lie beyond reach is re-checked only out_of_reach_recheck_s after its holder
// was last known alive.
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/dispatch/messages.hpp"
#include "centibots/dispatch/robot_registry.hpp"

namespace centibots::dispatch {

/// Replace job ids live above this base (team in bits 20..30, a counter below) so they never
/// collide with spare's placement ids nor with another team's replace jobs.
inline constexpr JobId kReplaceJobIdBase = 0x8000'0000U;

/// What the dispatcher's queue tells GuardRoster::needs_replacement.
struct GuardQueueState {
  /// Whether a replace job is still open or held; one that is not (handed over to another
  /// dispatcher) no longer blocks its post. Unset: every pending one is.
  std::function<bool(JobId)> under_way;
  /// Some guard job is still open: a post nobody holds yet.
  bool guard_posts_open = false;
};

class GuardRoster {
 public:
  GuardRoster(TeamId team, ProtectConfig config) : team_(team), config_(config) {}

  /// A guard job completed at now_s: `robot` now occupies the post.
  void post_taken(const Job& guard_job, RobotId robot, double now_s);
  /// A replace job completed by `robot` at now_s: it takes the post; returns who is relieved.
  std::optional<Relieve> replacement_arrived(const Job& replace_job, RobotId robot, double now_s);
  /// Carried news: `from` was relieved at the post of `job` (a guard or replace job) by `to`,
  /// alive there at seen_at_s. `to` holds the post unless the roster knows of a newer holder
  /// (news of an older hand-over arriving late). False when `job` is no post of ours.
  bool handed_over(const Job& job, RobotId from, RobotId to, double seen_at_s);
  /// `robot` is heard now working at the post of `job`, which the roster gives to another
  /// known there only from carried news (a post beyond reach): `robot` came since and relieved
  /// it on the spot (PostRelief), the news of it still on its way. It holds the post; true.
  /// False (nothing changed) for a post not beyond reach or held by `robot` already.
  bool heard_on_post(const Job& job, RobotId robot, double now_s);
  /// `robot` has left whatever post it occupied (it asked for work: a guard never does). Its
  /// post is vacant and gets a replace job (with no one to relieve) at the next check.
  void left_post(RobotId robot);
  /// Posts whose guard is low on battery or silent, vacant posts, and that have no
  /// replacement under way: one new replace job each.
  std::vector<Job> needs_replacement(const RobotRegistry& robots, double now_s,
                                     const GuardQueueState& queue = {});
  /// The robot currently guarding the post of guard job `post`.
  [[nodiscard]] std::optional<RobotId> occupant(JobId post) const;
  /// True when `robot` occupies the post that `job` (guard or replace job) is for.
  [[nodiscard]] bool holds(RobotId robot, JobId job) const;
  /// True when the robot occupies any post (it is busy, not idle).
  [[nodiscard]] bool is_guarding(RobotId robot) const;
  [[nodiscard]] std::size_t occupied_posts() const;
  /// The post a replace job refers to.
  [[nodiscard]] std::optional<JobId> post_of(JobId replace_job) const;

 private:
  struct Post {
    Job guard_job;
    std::optional<RobotId> occupant;
    std::optional<JobId> pending_replace;  ///< a replace job under way for this post
    double held_since_s = 0.0;             ///< when the occupant took the post
    /// The occupant was last known alive then, from carried news (handed_over).
    std::optional<double> news_s;
    /// News of this post was ever carried back: it lies beyond the base's radio reach, and
    /// whoever holds it is heard at best now and then (relayed by robots passing by).
    bool beyond_reach = false;
  };
  /// The post (guard job id) that guard or replace job `job` is for.
  [[nodiscard]] std::optional<JobId> post_id(JobId job) const;
  TeamId team_;
  ProtectConfig config_;
  std::map<JobId, Post> posts_;             ///< by guard job id
  std::map<JobId, JobId> replace_to_post_;  ///< replace job id -> guard job id
  JobId next_counter_ = 0;
};

}  // namespace centibots::dispatch
