#pragma once
// One team's dispatcher (paper section 4: "the metaphor ... is that of a taxi dispatcher").
// Sans-IO: a state machine fed with typed messages and the sim time, returning the messages
// to send. The process adapter and the in-process twin move them; this class never blocks,
// never reads a clock and knows nothing of DDS or the radio.
//
// Contract with the robots:
// - a robot holds at most one job of a dispatcher; asking again while holding one re-sends
//   it (the reply may have been lost on the radio), so a robot reports JobDone first;
// - a guard job is done when the robot reaches its post; it then keeps guarding;
// - JobDone may arrive more than once or for a re-queued job: the first report is recorded.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "centibots/dispatch/auction.hpp"
#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/dispatch/guard_roster.hpp"
#include "centibots/dispatch/job_book.hpp"
#include "centibots/dispatch/messages.hpp"
#include "centibots/dispatch/partition_plan.hpp"
#include "centibots/dispatch/robot_registry.hpp"
#include "centibots/dispatch/strategy.hpp"
#include "centibots/dispatch/travel_cost.hpp"

namespace centibots::dispatch {

struct DispatchStats {
  std::size_t assignments = 0;
  /// Reports of a job another robot had already done (the work was done twice; not re-recorded).
  std::size_t duplicate_completions = 0;
  /// The same robot reporting the same completion again (it had not heard us since): answered
  /// with an acknowledgement, neither re-recorded nor counted as a duplicate.
  std::size_t repeated_reports = 0;
  std::size_t unknown_completions = 0;    ///< reports of a job this dispatcher never had
  std::size_t requeued_jobs = 0;          ///< taken back from silent robots
  std::size_t reclaimed_jobs = 0;         ///< taken back from robots whose status disowned them
  std::size_t abandoned_jobs = 0;
  std::size_t rounds_opened = 0;
  std::size_t rounds_closed_all_answered = 0;
  std::size_t rounds_closed_timeout = 0;
  std::size_t bids_rejected = 0;
  std::size_t late_bids = 0;  ///< part of bids_rejected: the round had closed
  std::size_t claims_accepted = 0;
  std::size_t claims_rejected = 0;
  std::size_t replacements_created = 0;
  /// Carried news of a post handed over beyond radio reach (PostHandover) that reached us.
  std::size_t handovers_heard = 0;
  std::size_t reassigned_jobs = 0;  ///< held jobs given to a much closer robot (partition)
};

class Dispatcher {
 public:
  Dispatcher(DispatcherConfig config, std::shared_ptr<const TravelCost> cost);

  /// Jobs from the commander's split or a hand-over; known ids are ignored. They become this
  /// team's jobs. Returns how many were new.
  std::size_t add_jobs(const std::vector<Job>& jobs);
  /// The commander's count of the robots that prefer this team (TeamJobs::robots). The
  /// partition strategy plans that many regions from the first request on, instead of
  /// growing its plan with the requests (robots ask one after the other at the start); more
  /// robots asking than expected (fallbacks from another team) still grow it. Not called (a
  /// team the commander gave no count): the plan grows with the requests alone.
  void expect_robots(std::size_t robots) { expected_robots_ = robots; }
  /// What expect_robots last said; none when it was never called.
  [[nodiscard]] std::optional<std::size_t> expected_robots() const { return expected_robots_; }
  /// The building's radio as predicted from its map: the partition's link chains are laid
  /// by it when partition.links.by_radio is on. None: by travel spacing alone.
  void set_link_model(std::shared_ptr<const LinkModel> model) { link_model_ = std::move(model); }
  /// One incoming message at sim time now_s.
  std::vector<Outgoing> handle(const Incoming& message, double now_s);
  /// Time passes: auction deadlines, re-queue on silence, guard replacement.
  std::vector<Outgoing> tick(double now_s);
  /// Hand-over: every open or held job leaves this dispatcher (it stops dispatching them).
  std::vector<Job> release_unfinished();

  [[nodiscard]] const DispatcherConfig& config() const { return config_; }
  [[nodiscard]] const JobBook& jobs() const { return book_; }
  [[nodiscard]] const RobotRegistry& robots() const { return robots_; }
  [[nodiscard]] const GuardRoster& guards() const { return roster_; }
  [[nodiscard]] const PartitionPlan& partition() const { return plan_; }
  [[nodiscard]] const DispatchStats& stats() const { return stats_; }
  [[nodiscard]] std::optional<RoundId> open_round() const;
  /// No job is open or held.
  [[nodiscard]] bool finished() const;
  /// The preference input the dispatcher would use for `robot` (auction-as-managed ranks
  /// with it; exposed so tests and logs can see the overheard state).
  [[nodiscard]] PreferenceInput overheard_preference(RobotId robot, double now_s);

 private:
  using Out = std::vector<Outgoing>;
  void on_status(const RobotStatus& m, double now_s, Out& out);
  void on_request(const JobRequest& m, double now_s, Out& out);
  void on_query(const OpenJobsQuery& m, double now_s, Out& out);
  void on_bid(const Bid& m, double now_s, Out& out);
  void on_done(const JobDone& m, double now_s, Out& out);
  void on_claim(const JobClaim& m, double now_s, Out& out);
  void on_abandoned(const JobAbandoned& m, double now_s, Out& out);
  void on_handover(const PostHandover& m, double now_s, Out& out);
  /// `doer` did `job`: the book records it (the first report wins), the doer's count goes up
  /// and a robot that held the job is told someone else did it. False when it was done already.
  bool record_completion(JobId job, RobotId doer, double now_s, Out& out);

  /// Partition, managed modes: held jobs whose holder is still far away (stuck in a crowd)
  /// and that `robot` at `from_m` could reach in under half the holder's travel.
  /// Not those it gave back within requeue_after_s (gave_up_recently).
  std::vector<Job> overtakeable(RobotId robot, const Point2& from_m, double now_s) const;
  void close_round(bool timed_out, Out& out);
  void requeue_silent(double now_s, Out& out);
  /// How long `robot` may be silent before its jobs go back (requeue_silent).
  [[nodiscard]] double silence_allowed_s(RobotId robot, const RobotRecord& r) const;
  /// Held jobs of `m.robot` its status does not name: reopened once that lasts long enough.
  void reclaim_disowned(const RobotStatus& m, double now_s, Out& out);
  void replace_guards(double now_s, Out& out);
  /// Protect stage: the open guard posts go to the free robots, planned together
  /// (post_assignment.hpp). `asking` is free whatever its last status said (it asks for work).
  void plan_guard_posts(double now_s, std::optional<RobotId> asking, Out& out);
  /// Re-sends the held job, if any; true when it did.
  bool resend_held(RobotId robot, Out& out);
  void assign(RobotId robot, JobId job, Out& out);
  [[nodiscard]] std::vector<Job> nearby_of(const Job& job) const;
  /// Partition: where the owners of regions are (PartitionPlan::stealable's `where`).
  [[nodiscard]] std::function<std::optional<PartitionPlan::OwnerState>(RobotId)> owners(double now_s) const;
  /// Partition: the next open jobs of the robot's region after `job` (JobAssignment::ahead).
  [[nodiscard]] std::vector<Job> ahead_of(RobotId robot, const Job& job);
  /// Partition with link posts: where the robot stands once its region's tour is done.
  [[nodiscard]] std::optional<Point2> link_post_of(RobotId robot, const Job& job) const;
  [[nodiscard]] PreferenceParams params() const;
  void ensure_partition(double now_s);
  void refresh_region(const RobotStatus& m, Out& out);
  /// The open jobs this robot may be offered (not one it has just given back).
  [[nodiscard]] std::vector<Job> offerable(RobotId robot, double now_s) const;
  /// The robot gave the job back within requeue_after_s: not to be offered it again yet.
  [[nodiscard]] bool gave_up_recently(RobotId robot, JobId job, double now_s) const;
  /// What a robot needs for any post: alive, located, charged, not on a post, holding nothing.
  [[nodiscard]] bool fit_for_a_post(RobotId robot, const RobotRecord& r) const;
  std::vector<JobId> home_jobs(RobotId robot, double now_s);
  /// Where a robot is or will be: its held job's position, else its last known position.
  [[nodiscard]] std::optional<Point2> whereabouts(RobotId robot) const;

  DispatcherConfig config_;
  std::shared_ptr<const TravelCost> cost_;
  JobBook book_;
  RobotRegistry robots_;
  GuardRoster roster_;
  PartitionPlan plan_;
  double plan_built_at_s_ = 0.0;
  std::optional<std::size_t> expected_robots_;  ///< expect_robots; none: not known
  std::shared_ptr<const LinkModel> link_model_;
  /// Robots whose region's next jobs (JobAssignment::ahead) predate the last rebuild of the
  /// plan: their next status gets their held job again with the new ones.
  std::set<RobotId> stale_ahead_;
  /// More robots than regions: rebuild when the interval ends.
  bool rebuild_pending_ = false;
  /// Partition: job -> (robot, when) it was given back by; not offered to it again for
  /// requeue_after_s.
  std::map<JobId, std::pair<RobotId, double>> gave_up_;
  /// Jobs re-queued because their holder went silent, and when (requeue_silent).
  std::map<JobId, double> requeued_silent_s_;
  /// Partition: `robot`, idle, stands on its region's link post (within kOnLinkPostM).
  [[nodiscard]] bool on_link_post(RobotId robot) const;
  /// Partition: of `candidates`, drops those a robot on its link post must not leave it for
  /// (PartitionConfig::link_holds_for_silent_owner_after_s).
  void keep_link_post(RobotId robot, std::vector<Job>& candidates, double now_s) const;
  std::optional<AuctionRound> round_;
  RoundId last_round_ = 0;  ///< ids start at 1
  DispatchStats stats_;
  /// Held jobs their holder's status omits: since when, and for which holder.
  std::map<JobId, std::pair<RobotId, double>> disowned_since_s_;
};

}  // namespace centibots::dispatch
