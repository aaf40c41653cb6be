#pragma once
// Robot side of hierarchical dispatching (paper 4.2): "Each robot can register with multiple
// dispatching agents, one of which is considered preferred ... If a robot cannot contact its
// preferred dispatcher or if its preferred dispatcher does not have more jobs available, the
// robot automatically asks the other dispatchers for jobs." Sans-IO like the dispatcher: the
// robot brain tells it what happened and when, and it says whom to ask next.
#include <map>
#include <optional>
#include <vector>

#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/dispatch/job.hpp"

namespace centibots::dispatch {

/// Dispatchers are named by their team.
using DispatcherId = TeamId;

class DispatcherChooser {
 public:
  /// `known` lists the dispatchers in fallback order; `preferred` is tried first.
  DispatcherChooser(std::vector<DispatcherId> known, DispatcherId preferred, ChooserConfig config);

  /// The robot wants a job: whom to ask now (and the request counts as sent at now_s).
  /// nullopt when every dispatcher is marked unreachable or empty; ask again later.
  std::optional<DispatcherId> begin_request(double now_s);
  /// The dispatcher answered with a job: done; it becomes the one the robot works for.
  void on_job(DispatcherId from, double now_s);
  /// The dispatcher has no jobs: marks it empty and returns whom to ask next, if anyone.
  std::optional<DispatcherId> on_no_jobs(DispatcherId from, double now_s);
  /// Time passes: if the pending request timed out, marks that dispatcher unreachable and
  /// returns whom to ask next, if anyone.
  std::optional<DispatcherId> poll(double now_s);
  /// The service registry says the dispatcher is gone (lease expired): never ask it again
  /// until it reappears. If the pending request was to it, returns whom to ask instead.
  std::optional<DispatcherId> mark_dead(DispatcherId d, double now_s);
  void mark_alive(DispatcherId d);

  [[nodiscard]] std::optional<DispatcherId> pending() const { return pending_; }
  [[nodiscard]] std::optional<DispatcherId> current() const { return current_; }
  [[nodiscard]] DispatcherId preferred() const { return preferred_; }
  /// Candidates in the order they would be asked at now_s.
  [[nodiscard]] std::vector<DispatcherId> candidates(double now_s) const;

 private:
  struct Mark {
    double retry_at_s = 0.0;
    bool dead = false;
  };
  std::optional<DispatcherId> ask_next(double now_s);
  [[nodiscard]] bool available(DispatcherId d, double now_s) const;

  std::vector<DispatcherId> order_;  ///< preferred first, then the others as listed
  DispatcherId preferred_;
  ChooserConfig config_;
  std::map<DispatcherId, Mark> marks_;
  std::vector<DispatcherId> tried_;  ///< asked during the current request
  std::optional<DispatcherId> pending_;
  double pending_since_s_ = 0.0;
  std::optional<DispatcherId> current_;
};

}  // namespace centibots::dispatch
