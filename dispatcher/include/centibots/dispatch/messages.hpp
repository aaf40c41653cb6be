#pragma once
// The typed messages a Dispatcher consumes and produces (sans-IO: the process adapter or the
// in-process twin moves them over the radio; the dispatcher only sees them with a time).
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "centibots/dispatch/job.hpp"

namespace centibots::dispatch {

using RoundId = std::uint64_t;

/// What a robot says it is doing in its status message.
enum class TaskStatus : std::uint8_t { idle, travelling, working, returning, charging, failed };

// ---- robot -> dispatcher ---------------------------------------------------------------

/// The once-a-second status every robot sends to the command center; dispatchers overhear it
/// (paper 4.2: "each dispatcher/auctioneer eavesdrop[s] on these update messages").
struct RobotStatus {
  RobotId robot = 0;
  Point2 position_m;
  double battery = 1.0;  ///< charge in [0, 1]
  TaskStatus task_status = TaskStatus::idle;
  std::optional<JobId> current_job;
};

/// Managed mode: "when a robot is ready to work, it informs the dispatcher by communicating
/// its position and battery level" (paper 4). In auction-as-managed mode the request may omit
/// them: the dispatcher uses the status it overheard.
struct JobRequest {
  RobotId robot = 0;
  std::optional<Point2> position_m;
  std::optional<double> battery;  ///< charge in [0, 1]
  std::uint32_t jobs_done = 0;    ///< jobs this robot has completed so far (any dispatcher)
};

/// Auction mode: the robot asks for the list of open jobs.
struct OpenJobsQuery {
  RobotId robot = 0;
};

/// Auction mode: the robot's ranked list of jobs for one round, best first.
struct Bid {
  RobotId robot = 0;
  RoundId round = 0;
  std::vector<JobId> ranked;
};

/// A job finished. May arrive twice (relayed, or done by two robots): recorded once.
struct JobDone {
  RobotId robot = 0;
  JobId job = 0;
};

/// An idle robot took a nearby job without a round trip (paper 4.2, "nearby jobs"); it is
/// already on its way and tells the dispatcher when it can.
struct JobClaim {
  RobotId robot = 0;
  JobId job = 0;
};

/// The robot gives a job back (battery low, path blocked); it goes back in the queue.
struct JobAbandoned {
  RobotId robot = 0;
  JobId job = 0;
};

/// Protect stage, news carried back (ours; paper section 3's replace(agent1, agent2) at a post
/// beyond the base's radio reach): `robot` was relieved at its post by `holder`, which came
/// there on job `job` (a guard or a replace job) and was alive at `seen_at_s`. The holder
/// told it over one hop (robot::PostRelief); the relieved guard brings the news back, so the
/// dispatcher learns who holds the post without ever hearing the holder itself.
struct PostHandover {
  RobotId robot = 0;   ///< the relieved guard, who reports
  RobotId holder = 0;  ///< who holds the post now
  JobId job = 0;       ///< the job the holder came on
  double seen_at_s = 0.0;
};

using Incoming = std::variant<RobotStatus, JobRequest, OpenJobsQuery, Bid, JobDone, JobClaim,
                              JobAbandoned, PostHandover>;

// ---- dispatcher -> robot ---------------------------------------------------------------

struct JobAssignment {
  RobotId robot = 0;
  Job job;
  /// Open jobs near the assigned one, which the robot may claim afterwards without asking
  /// (nearby strategy); empty when nearby jobs are disabled.
  std::vector<Job> nearby_open;
  /// Partition strategy (ours): the next open jobs of the robot's own region, in its tour
  /// order. The robot works through them without a round trip, claiming each as it starts it,
  /// so a robot that finishes a job out of radio range keeps working its region instead of
  /// idling until it finds the network again (the paper's 2-minute wait, 4.2).
  std::vector<Job> ahead;
  /// Partition strategy with link posts (ours, link_posts.hpp): once its region's tour is done,
  /// the robot stands here as a radio link for the robots still working farther out.
  std::optional<Point2> link_post_m;
};

enum class NoJobReason : std::uint8_t {
  queue_empty,     ///< nothing open: ask another dispatcher (load balancing, paper 4.2)
  bids_exhausted,  ///< every job of the bid was taken by better-placed bidders: ask again
  wrong_mode,      ///< the request does not fit this dispatcher's mode
};
struct NoJob {
  RobotId robot = 0;
  NoJobReason reason = NoJobReason::queue_empty;
};

/// Auction mode: the open jobs, and the round to bid in.
struct OpenJobsOffer {
  RobotId robot = 0;
  RoundId round = 0;
  double closes_at_s = 0.0;
  std::vector<Job> jobs;
  /// Partition strategy: the open jobs of the robot's own region, in planned tour order, and
  /// the jobs of other regions it may steal (see PreferenceInput).
  std::vector<JobId> home_jobs;
  std::optional<std::vector<JobId>> stealable;
};

enum class BidRejectReason : std::uint8_t {
  round_closed,   ///< the bid arrived after its round closed (late bid)
  unknown_round,  ///< no such round was ever opened
  not_a_bidder,   ///< the robot did not ask for the jobs of this round
  duplicate_bid,  ///< the robot already bid in this round
};
struct BidRejected {
  RobotId robot = 0;
  RoundId round = 0;
  BidRejectReason reason = BidRejectReason::round_closed;
};

enum class ClaimRejectReason : std::uint8_t { unknown_job, already_done, taken };
struct ClaimAccepted {
  RobotId robot = 0;
  JobId job = 0;
  /// Only in the dispatcher's record, not on the radio: this answers a completion reported
  /// again (the robot did not hear the first answer), it hands out nothing.
  bool acknowledges_done = false;
};
struct ClaimRejected {
  RobotId robot = 0;
  JobId job = 0;
  ClaimRejectReason reason = ClaimRejectReason::taken;
  std::optional<RobotId> holder;  ///< who holds the job, when taken
};

/// Why a job was taken back from a robot. Only the dispatcher's record uses it: on the radio
/// a JobRevoked says just robot and job.
enum class RevokeReason : std::uint8_t {
  silent,      ///< its holder was not heard for requeue_after_s (paper 4.2)
  disowned,    ///< its heard holder's statuses stopped naming it
  replanned,   ///< the partition plan changed: the job goes back to its region
  taken_over,  ///< a clearly closer robot got it
  done_by_other,  ///< another robot reported it done
  reminder,    ///< not a re-queue: the robot still works on a job that is somebody else's
};
std::string_view to_string(RevokeReason reason);

/// The job was taken back (the robot was silent too long, or another robot took it over).
struct JobRevoked {
  RobotId robot = 0;
  JobId job = 0;
  RevokeReason reason = RevokeReason::silent;
};

/// Protect stage: the replacement has arrived; the relieved guard may head home.
struct Relieve {
  RobotId robot = 0;
  RobotId replaced_by = 0;
  JobId post = 0;  ///< the guard job whose post is handed over
};

using Outgoing = std::variant<JobAssignment, NoJob, OpenJobsOffer, BidRejected, ClaimAccepted,
                              ClaimRejected, JobRevoked, Relieve>;

/// The robot a message is addressed to.
RobotId destination(const Outgoing& message);

}  // namespace centibots::dispatch
