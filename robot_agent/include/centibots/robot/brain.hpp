#pragma once
// The robot behaviour loop (paper section 4): register with dispatchers, ask for jobs
// (managed: status + request; auction: fetch the open jobs, rank them with the preference
// function, bid), execute them as acts, report JobDone, send status every second, report
// the OOI. Connectivity loss (4.2): after connectivity_wait_s with no answer, drive back
// toward the start while asking, and take nearby jobs meanwhile. Low battery: give the job
// back (guards wait for their replacement) and head home. A guard relieved on the spot by a
// robot that reached its post after it (PostRelief, one hop) drives back the same way, carrying
// the news of who holds the post (PostHandover) until a dispatcher answers.
// Driven by step(now_s) from one thread; the radio's handlers must run on the same thread.
#include <functional>
#include <memory>
#include <optional>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "centibots/common/radio.hpp"
#include "centibots/dispatch/dispatcher_chooser.hpp"
#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/dispatch/travel_cost.hpp"
#include "centibots/robot/acts.hpp"
#include "centibots/robot/make_way.hpp"
#include "centibots/robot/messages.hpp"

namespace centibots::robot {

struct BrainConfig {
  std::uint32_t robot = 0;
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();  ///< where it started (the command center)
  std::vector<dispatch::TeamId> teams{0};             ///< dispatchers in fallback order
  dispatch::TeamId preferred_team = 0;
  dispatch::DispatchMode mode = dispatch::DispatchMode::managed;
  dispatch::StrategyKind strategy = dispatch::StrategyKind::clustering;  ///< auction ranking
  dispatch::ChooserConfig chooser;
  ActParams acts;
  MakeWayParams make_way;
  double status_period_s = 1.0;
  double connectivity_wait_s = 120.0;  ///< paper 4.2: "2 minutes" by default
  /// Completions unconfirmed, nothing to do, nothing heard this long: head back to report
  /// them now rather than after connectivity_wait_s (ours; 0 turns it off).
  double report_carry_after_s = 15.0;
  /// Idle (nothing to do, nothing to report) and nothing heard this long: drive back toward
  /// the start until a dispatcher is heard, and stay there, as a radio link for the robots
  /// still out (the paper's blended link role, 4.2; ours, issue 5). 0: off, the paper's wait of
  /// connectivity_wait_s where the robot stands.
  double link_regain_after_s = 0.0;
  /// Its region's tour done, a robot given a link post (dispatch::JobAssignment::link_post_m)
  /// drives there and waits this long for the network before report_carry_after_s and
  /// link_regain_after_s send it back (ours; dispatch/link_posts.hpp). Heard, it stays.
  double link_post_hold_s = 40.0;
  double request_retry_s = 2.0;        ///< nobody had jobs: ask again after this long
  double battery_home_below = 0.15;    ///< charge in [0, 1]
  double ooi_retry_s = 2.0;
  double ooi_carry_after_s = 10.0;     ///< unacknowledged this long: carry the news home
  double nearby_radius_m = 6.0;
  /// An answer from a dispatcher confirms the completions sent to it at most this long before
  /// (the radio's latency is milliseconds): one sent earlier, while out of range, may have been
  /// lost though the answer came, and is sent again.
  double done_confirm_window_s = 1.0;
  /// A robot that reaches a guard post tells the robots next to it so (PostRelief, one hop),
  /// at once and every request_retry_s for this long: a guard that held the post before it is
  /// relieved on the spot, whether or not either is in reach of the base (ours).
  double relieve_announce_s = 10.0;
};

class RobotBrain {
 public:
  enum class Mode : std::uint8_t {
    kIdle, kWaiting, kWorking, kGuarding, kReturning, kHeadingHome, kCarryingOoi, kHome
  };
  RobotBrain(BrainConfig config, const PathPlanner& planner,
             std::shared_ptr<const dispatch::TravelCost> cost, Drive& drive, const Body& body,
             radio::Radio& radio);
  void step(double now_s);
  /// Where the brain tells why it gave a job back (a process logs it; the twin ignores it).
  void set_event_log(std::function<void(const std::string&)> log) { event_log_ = std::move(log); }
  /// Called when this robot finishes a job in the field (its act succeeded), before the
  /// dispatcher has heard of it: ground truth for measuring, never used by the brain itself.
  void set_job_done_hook(std::function<void(const dispatch::Job&)> hook) { job_done_hook_ = std::move(hook); }

  [[nodiscard]] Mode mode() const { return mode_; }
  [[nodiscard]] std::string_view mode_name() const;
  [[nodiscard]] const std::optional<dispatch::Job>& job() const { return job_; }
  [[nodiscard]] const Act* act() const { return act_.get(); }
  [[nodiscard]] std::uint32_t jobs_done() const { return jobs_done_; }
  [[nodiscard]] bool ooi_reported() const { return ooi_acked_; }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& ooi_seen_m() const { return ooi_m_; }

 private:
  void register_handlers();
  void heard_from(const radio::Envelope& e);
  void send_request(dispatch::TeamId team);
  void ask_for_work();
  void start_job(const dispatch::Job& job);
  void finish_job(bool succeeded);
  bool try_nearby();
  void go(Mode mode, const Eigen::Vector2d& goal_m);
  void drop_job();
  void send_status();
  void report_ooi();
  /// Pressed against a body on the way its act drives: ask the robots nearby to clear it.
  void ask_way();
  /// A robot without a job steps the drive it took to get out of the way (parking against a
  /// wall, making way for another), if any, and stops when it ends.
  void step_aside(const ActInput& in);
  /// Another robot asked us to clear its way (make_way.hpp).
  void make_way(const MakeWay& m);
  /// The same for a guard: it parks off the way, within reach of its post.
  void guard_make_way(const Eigen::Vector2d& here, const std::vector<Eigen::Vector2d>& way, std::uint32_t asker);
  /// Guarding, our arrival unconfirmed for report_carry_after_s: off toward the start to
  /// report it (and that the post lies beyond reach), then back (once per post).
  void report_arrival();
  /// Guarding: tell the robots next to us that we hold our post now (PostRelief).
  void announce_post();
  /// Another robot has reached a post: if it is ours and we got there first, we are relieved,
  /// leave and carry the news back (replace(agent1, agent2) done on the spot).
  void on_post_relief(const PostRelief& m);
  [[nodiscard]] bool heard_recently() const;
  [[nodiscard]] bool should_head_back() const;
  [[nodiscard]] static dispatch::TeamId team_of(const radio::Envelope& e);
  [[nodiscard]] dispatch::Point2 position() const;

  BrainConfig config_;
  const PathPlanner& planner_;
  std::shared_ptr<const dispatch::TravelCost> cost_;
  Drive& drive_;
  const Body& body_;
  radio::Radio& radio_;
  dispatch::DispatcherChooser chooser_;
  Mode mode_ = Mode::kIdle;
  std::unique_ptr<Act> act_;
  std::optional<dispatch::Job> job_;
  std::vector<dispatch::Job> nearby_known_;
  /// The rest of our region's tour as of the last assignment (partition strategy).
  std::vector<dispatch::Job> ahead_;
  std::set<dispatch::JobId> done_;
  /// Search jobs this robot gave back because its sweep short of the node would not see
  /// enough of the node's view, and how often: each try asks for less (start_job).
  std::map<dispatch::JobId, int> view_refusals_;
  /// Completions not yet known to have arrived: re-sent before every request and
  /// periodically, so a JobDone lost out of range is not lost for good. An answer from the
  /// dispatcher confirms only those last sent shortly before it (done_confirm_window_s).
  struct PendingDone {
    dispatch::Job job;
    double sent_s = 0.0;
  };
  std::vector<PendingDone> unconfirmed_done_;
  void send_done(PendingDone& p);
  /// News of posts handed over to us on the spot, carried until a dispatcher of the post's
  /// team answers (confirmed like completions, done_confirm_window_s).
  struct PendingNews {
    dispatch::PostHandover news;
    dispatch::TeamId team = 0;
    double sent_s = 0.0;
  };
  std::vector<PendingNews> carried_news_;
  void send_news(PendingNews& p);
  double on_post_since_s_ = 0.0;  ///< when we reached the post we guard
  double announce_until_s_ = 0.0;
  double next_announce_s_ = 0.0;
  std::uint32_t jobs_done_ = 0;
  BodyState state_;
  std::vector<Sighting> sightings_;
  double now_s_ = 0.0;
  double last_heard_s_ = 0.0;
  double returning_since_s_ = 0.0;
  /// Back in reach after driving back: stay put (no parking), it may be the link for robots
  /// farther out; cleared by the next job.
  bool keep_still_ = false;
  /// The link post of our last assignment, taken once the tour is done (idle).
  std::optional<Eigen::Vector2d> tour_post_;
  /// The link post we stand on (or drive to), and until when we wait there unheard.
  std::optional<Eigen::Vector2d> link_post_;
  double link_post_until_s_ = 0.0;
  /// Idle with a tour post: drive there and stand as a link.
  void take_tour_post();
  double next_status_s_ = 0.0;
  double next_request_s_ = 0.0;
  double next_done_resend_s_ = 0.0;
  double next_make_way_s_ = 0.0;
  std::optional<Eigen::Vector2d> ooi_m_;
  double ooi_seen_s_ = 0.0;
  double next_ooi_s_ = 0.0;
  bool ooi_acked_ = false;
  std::function<void(const std::string&)> event_log_;
  std::function<void(const dispatch::Job&)> job_done_hook_;
};

}  // namespace centibots::robot
