#include "centibots/dispatch/job_book.hpp"

namespace centibots::dispatch {

bool JobBook::add(const Job& job) {
  return entries_.emplace(job.id, Entry{job, JobState::open, std::nullopt}).second;
}

const Job* JobBook::find(JobId id) const {
  auto it = entries_.find(id);
  return it == entries_.end() ? nullptr : &it->second.job;
}

std::optional<JobState> JobBook::state(JobId id) const {
  auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  return it->second.state;
}

std::optional<RobotId> JobBook::holder(JobId id) const {
  auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  return it->second.holder;
}

std::vector<Job> JobBook::open_jobs() const {
  std::vector<Job> out;
  for (const auto& [id, e] : entries_) {
    if (e.state == JobState::open) out.push_back(e.job);
  }
  return out;
}

std::vector<Job> JobBook::all_jobs() const {
  std::vector<Job> out;
  out.reserve(entries_.size());
  for (const auto& [id, e] : entries_) out.push_back(e.job);
  return out;
}

std::size_t JobBook::count(JobState s) const {
  std::size_t n = 0;
  for (const auto& [id, e] : entries_) n += e.state == s ? 1 : 0;
  return n;
}

std::vector<std::pair<Job, RobotId>> JobBook::assigned_jobs() const {
  std::vector<std::pair<Job, RobotId>> out;
  for (const auto& [id, e] : entries_) {
    if (e.state == JobState::assigned && e.holder) out.emplace_back(e.job, *e.holder);
  }
  return out;
}

std::vector<JobId> JobBook::held_by(RobotId robot) const {
  std::vector<JobId> out;
  for (const auto& [id, e] : entries_) {
    if (e.state == JobState::assigned && e.holder == robot) out.push_back(id);
  }
  return out;
}

bool JobBook::assign(JobId id, RobotId robot) {
  auto it = entries_.find(id);
  if (it == entries_.end() || it->second.state != JobState::open) return false;
  it->second.state = JobState::assigned;
  it->second.holder = robot;
  return true;
}

bool JobBook::reopen(JobId id) {
  auto it = entries_.find(id);
  if (it == entries_.end() || it->second.state != JobState::assigned) return false;
  it->second.state = JobState::open;
  it->second.holder.reset();
  return true;
}

bool JobBook::complete(JobId id, RobotId robot, double time_s) {
  auto it = entries_.find(id);
  if (it == entries_.end() || it->second.state == JobState::done) return false;
  // A handed-over job completed here still counts: the robot did the work; the receiving
  // dispatcher will see a duplicate if its own robot also does it.
  it->second.state = JobState::done;
  it->second.holder = robot;
  completions_.push_back({id, robot, time_s});
  return true;
}

std::vector<Job> JobBook::release_unfinished() {
  std::vector<Job> out;
  for (auto& [id, e] : entries_) {
    if (e.state == JobState::open || e.state == JobState::assigned) {
      e.state = JobState::handed_over;
      e.holder.reset();
      out.push_back(e.job);
    }
  }
  return out;
}

}  // namespace centibots::dispatch
