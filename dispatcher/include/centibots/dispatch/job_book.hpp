#pragma once
// The job queue of one dispatcher: every job's state, who holds it, and the completion record
// (each job completed once; later reports of the same job are counted, not recorded).
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "centibots/dispatch/job.hpp"

namespace centibots::dispatch {

enum class JobState : std::uint8_t {
  open,         ///< waiting for a robot
  assigned,     ///< a robot holds it
  done,         ///< completed (recorded once)
  handed_over,  ///< given to another dispatcher; no longer ours to dispatch
};

/// One completion, for plots of jobs completed against time (paper Fig. 8).
struct CompletionRecord {
  JobId job = 0;
  RobotId robot = 0;
  double time_s = 0.0;
};

class JobBook {
 public:
  /// Adds a job; false when the id is already known (a hand-over that arrives twice).
  bool add(const Job& job);
  [[nodiscard]] const Job* find(JobId id) const;
  [[nodiscard]] std::optional<JobState> state(JobId id) const;
  [[nodiscard]] std::optional<RobotId> holder(JobId id) const;
  [[nodiscard]] bool is_open(JobId id) const { return state(id) == JobState::open; }
  /// Open jobs in ascending id order.
  [[nodiscard]] std::vector<Job> open_jobs() const;
  [[nodiscard]] std::vector<Job> all_jobs() const;
  [[nodiscard]] std::size_t count(JobState s) const;
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  /// Held jobs with their holders, ascending ids.
  [[nodiscard]] std::vector<std::pair<Job, RobotId>> assigned_jobs() const;
  /// The jobs a robot holds, ascending ids.
  [[nodiscard]] std::vector<JobId> held_by(RobotId robot) const;

  /// open -> assigned. False (and no change) unless the job is open.
  bool assign(JobId id, RobotId robot);
  /// assigned -> open. False unless assigned.
  bool reopen(JobId id);
  /// Records the completion; false when the job was already done (a duplicate) or unknown.
  bool complete(JobId id, RobotId robot, double time_s);
  /// Open and assigned jobs become handed_over and are returned (ascending ids).
  std::vector<Job> release_unfinished();

  [[nodiscard]] const std::vector<CompletionRecord>& completions() const { return completions_; }

 private:
  struct Entry {
    Job job;
    JobState state = JobState::open;
    std::optional<RobotId> holder;
  };
  std::map<JobId, Entry> entries_;
  std::vector<CompletionRecord> completions_;
};

}  // namespace centibots::dispatch
