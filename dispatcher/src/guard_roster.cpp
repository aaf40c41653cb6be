#include "centibots/dispatch/guard_roster.hpp"

namespace centibots::dispatch {

void GuardRoster::post_taken(const Job& guard_job, RobotId robot) {
  Post& p = posts_[guard_job.id];
  p.guard_job = guard_job;
  p.occupant = robot;
}

std::optional<Relieve> GuardRoster::replacement_arrived(const Job& replace_job, RobotId robot) {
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
  p.pending_replace.reset();
  return relieve;
}

std::vector<Job> GuardRoster::needs_replacement(const RobotRegistry& robots, double now_s) {
  std::vector<Job> out;
  for (auto& [post_id, p] : posts_) {
    if (p.pending_replace || !p.occupant) continue;
    const RobotRecord* r = robots.find(*p.occupant);
    const bool silent = r == nullptr || now_s - r->last_heard_s > config_.guard_silent_after_s;
    const bool weak = r != nullptr && r->battery < config_.replace_below_battery;
    if (!silent && !weak) continue;
    Job j = p.guard_job;
    j.id = kReplaceJobIdBase | ((team_ & 0x7FFU) << 20U) | (next_counter_++ & 0xFFFFFU);
    j.kind = JobKind::replace;
    j.team = team_;
    j.replaces = *p.occupant;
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
