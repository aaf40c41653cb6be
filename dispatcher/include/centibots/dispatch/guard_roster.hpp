#pragma once
// Protect stage: who occupies each guard post, and when a post needs a replacement.
// Paper section 3/4: robots low on battery are replaced, replace(agent1, agent2); a guard
// that dies is replaced the same way. The replacement is an ordinary job of kind `replace`
// at the post, which the dispatcher hands to an idle robot; when it completes, the old guard
// is relieved and the newcomer holds the post.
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

class GuardRoster {
 public:
  GuardRoster(TeamId team, ProtectConfig config) : team_(team), config_(config) {}

  /// A guard job completed: `robot` now occupies the post.
  void post_taken(const Job& guard_job, RobotId robot);
  /// A replace job completed by `robot`: it takes the post; returns who is relieved.
  std::optional<Relieve> replacement_arrived(const Job& replace_job, RobotId robot);
  /// Posts whose guard is low on battery or silent, and that have no replacement under way:
  /// one new replace job each.
  std::vector<Job> needs_replacement(const RobotRegistry& robots, double now_s);
  /// The robot currently guarding the post of guard job `post`.
  [[nodiscard]] std::optional<RobotId> occupant(JobId post) const;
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
  };
  TeamId team_;
  ProtectConfig config_;
  std::map<JobId, Post> posts_;             ///< by guard job id
  std::map<JobId, JobId> replace_to_post_;  ///< replace job id -> guard job id
  JobId next_counter_ = 0;
};

}  // namespace centibots::dispatch
