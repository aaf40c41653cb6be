#include "centibots/dispatch/guard_roster.hpp"

#include <algorithm>
#include <limits>

namespace centibots::dispatch {

void GuardRoster::post_taken(const Job& guard_job, RobotId robot, double now_s) {
  Post& p = posts_[guard_job.id];
  p.guard_job = guard_job;
  p.occupant = robot;
  p.held_since_s = now_s;
  p.news_s.reset();
}

std::optional<Relieve> GuardRoster::replacement_arrived(const Job& replace_job, RobotId robot,
                                                        double now_s) {
  auto link = replace_to_post_.find(replace_job.id);
  if (link == replace_to_post_.end()) return std::nullopt;
  auto it = posts_.find(link->second);
  if (it == posts_.end()) return std::nullopt;
  Post& p = it->second;
  std::optional<Relieve> relieve;
  if (p.occupant && *p.occupant != robot) {
    relieve = Relieve{*p.occupant, robot, p.guard_job.id};
  }
  p.occupant = robot;
  p.held_since_s = now_s;
  p.news_s.reset();
  if (p.pending_replace == replace_job.id) p.pending_replace.reset();
  return relieve;
}

std::optional<JobId> GuardRoster::post_id(JobId job) const {
  if (posts_.count(job) != 0) return job;
  if (auto link = replace_to_post_.find(job); link != replace_to_post_.end()) return link->second;
  return std::nullopt;
}

bool GuardRoster::handed_over(const Job& job, RobotId from, RobotId to, double seen_at_s) {
  std::optional<JobId> post = post_id(job.id);
  // A guard job whose own completion we never heard (it was done out of reach): the news is
  // the first we learn of its post.
  if (!post && job.kind == JobKind::guard) post = job.id;
  if (!post) return false;
  Post& p = posts_[*post];
  if (job.kind == JobKind::guard) p.guard_job = job;
  if (p.pending_replace == job.id) p.pending_replace.reset();
  p.beyond_reach = true;
  if (p.occupant == to) {
    p.news_s = std::max(p.news_s.value_or(seen_at_s), seen_at_s);
    return true;
  }
  // The reporter was the occupant (or nobody was), or the news is newer than the occupant's
  // arrival: `to` holds the post. Otherwise a later holder already took it from `to`, and this
  // is old news that took longer to come back.
  if (p.occupant && p.occupant != from && seen_at_s < p.held_since_s) return true;
  p.occupant = to;
  p.held_since_s = seen_at_s;
  p.news_s = seen_at_s;
  return true;
}

bool GuardRoster::heard_on_post(const Job& job, RobotId robot, double now_s) {
  const std::optional<JobId> post = post_id(job.id);
  if (!post) return false;
  Post& p = posts_[*post];
  if (!p.beyond_reach || p.occupant == robot) return false;
  // Two robots on one post settle it between them (the first comer leaves, robot::PostRelief):
  // the one heard there now is the one that stays. Told it does not hold the post, it would
  // leave it empty (the twin, 12 m radio, 20 robots: the news of the guard it relieved came
  // back first, and the reminder sent it off).
  p.occupant = robot;
  p.held_since_s = now_s;
  p.news_s = now_s;
  if (p.pending_replace == job.id) p.pending_replace.reset();
  return true;
}

void GuardRoster::left_post(RobotId robot) {
  for (auto& [id, p] : posts_) {
    if (p.occupant != robot) continue;
    p.occupant.reset();
    p.news_s.reset();
  }
}

std::vector<Job> GuardRoster::needs_replacement(const RobotRegistry& robots, double now_s,
                                               const GuardQueueState& queue) {
  std::vector<Job> out;
  for (auto& [post_id, p] : posts_) {
    // A replace job that left the queue undone (handed over to another dispatcher) is no
    // longer under way: the post must not wait for it for good.
    if (p.pending_replace && queue.under_way && !queue.under_way(*p.pending_replace)) p.pending_replace.reset();
    if (p.pending_replace) continue;
    if (p.occupant) {
      const RobotRecord* r = robots.find(*p.occupant);
      // Heard directly, or known alive from carried news, whichever is later. The holder of
      // a post beyond radio reach is silent but for the odd status relayed by a robot passing
      // by: its silence says nothing, and it is re-checked only after out_of_reach_recheck_s
      // (see ProtectConfig). Taken for dead guard_silent_after_s after such a status, each
      // holder there was replaced in turn, a rotation without end (the twin with a 6 m radio
      // range: 35 to 42 replace jobs for 16 posts; 1 to 10 with this rule).
      const double heard_s = r != nullptr ? r->last_heard_s : -std::numeric_limits<double>::infinity();
      const double alive_s = p.news_s ? std::max(heard_s, *p.news_s) : heard_s;
      const double silent_after_s =
          p.beyond_reach ? config_.out_of_reach_recheck_s : config_.guard_silent_after_s;
      // The re-check of a post beyond reach (on silence alone: its holder is most likely
      // alive) waits while some post has no guard at all: spare robots go there first.
      const bool silent = now_s - alive_s > silent_after_s && !(p.beyond_reach && queue.guard_posts_open);
      const bool weak = r != nullptr && r->battery < config_.replace_below_battery;
      if (!silent && !weak) continue;
    }
    Job j = p.guard_job;
    j.id = kReplaceJobIdBase | ((team_ & 0x7FFU) << 20U) | (next_counter_++ & 0xFFFFFU);
    j.kind = JobKind::replace;
    j.team = team_;
    j.replaces = p.occupant;  // none for a vacant post
    p.pending_replace = j.id;
    replace_to_post_[j.id] = post_id;
    out.push_back(j);
  }
  return out;
}

std::optional<RobotId> GuardRoster::occupant(JobId post) const {
  auto it = posts_.find(post);
  if (it == posts_.end()) return std::nullopt;
  return it->second.occupant;
}

bool GuardRoster::holds(RobotId robot, JobId job) const {
  const auto post = post_id(job);
  return post && occupant(*post) == robot;
}

bool GuardRoster::is_guarding(RobotId robot) const {
  for (const auto& [id, p] : posts_) {
    if (p.occupant == robot) return true;
  }
  return false;
}

std::size_t GuardRoster::occupied_posts() const {
  std::size_t n = 0;
  for (const auto& [id, p] : posts_) n += p.occupant ? 1 : 0;
  return n;
}

std::optional<JobId> GuardRoster::post_of(JobId replace_job) const {
  auto it = replace_to_post_.find(replace_job);
  if (it == replace_to_post_.end()) return std::nullopt;
  return it->second;
}

}  // namespace centibots::dispatch
