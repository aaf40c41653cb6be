#pragma once
// The paper's act types (section 3, Figure 2) as small state machines the brain steps:
// map, search-for(robot, OOI, node), guard(agent, object), replace(agent1, agent2),
// video(direction), track(object), search(room) and rotate(angle). Each act commands the
// Drive and watches the body and camera; none blocks, reads a clock or touches the radio
// (the brain reports for them).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "centibots/robot/devices.hpp"
#include "centibots/robot/path_planner.hpp"

namespace centibots::robot {

enum class ActStatus : std::uint8_t { kRunning, kSucceeded, kFailed };

struct ActInput {
  double now_s = 0.0;
  BodyState body;
  std::vector<Sighting> sightings;
};

struct ActParams {
  double rotate_rate_radps = 1.0;  ///< camera sweep turn rate (2 pi / rate = one sweep)
  double goal_tolerance_m = 0.3;
  double stuck_after_s = 8.0;       ///< no 0.3 m of progress this long: replan
  int max_replans = 6;
  double evade_after_bumped_s = 1.0;  ///< pressed against a robot this long: back off
  double evade_s = 1.5;
  /// Where a robot backed off from a body it bumped into, its next plans keep clear of a disc
  /// this far ahead of where it was, of this radius (the other body's plus its own), for this
  /// long: a guard holding its post in a corridor is passed around, a jammed door avoided
  /// for another while it clears. Bumpers are all an explorer has to know of other robots.
  double bump_obstacle_ahead_m = 0.5;
  double bump_obstacle_radius_m = 0.55;
  double bump_memory_s = 30.0;
  /// Pressed against the same place this many times before (bumps remembered): the body there
  /// does not move on (a guard on its post), so the way round it is taken however long,
  /// rather than the direct way into it until the jam gives up (at 2 max_replans evasions).
  /// Fewer is worse in a crowd that does move on: 1, the twin's 100-robot mission took 245 s
  /// against 230 s (seeds 1-7); 6 gave 226 s. 0: never.
  int bumps_before_long_way = 6;
  /// A drive may take this many times its planned length at nominal speed (plus 30 s);
  /// then it ends as if stuck (the body's follower may orbit a waypoint it cannot settle on).
  double time_budget_factor = 3.0;
  double nominal_speed_mps = 0.5;
  /// A guard parks this far from its post at most, against the nearest wall (0: on the post).
  double guard_park_shift_m = 1.0;
  /// A drive that gives up this close to the goal, with the goal in straight sight, counts it
  /// reached (a crowd around a guard post; a search-for then checks its view, below).
  double near_enough_m = 3.5;
  /// A search-for that stops short of its node (a crowd, a dead robot in the only door) sweeps
  /// from where it stands only when that sweep sees this fraction of what a sweep at the node
  /// would (sweep_view.hpp), with the node in straight sight; otherwise it gives the job
  /// back, for another robot to reach. Within search_at_node_m of the node it just sweeps.
  /// (The brain lowers the fraction for a job the robot gave back this way before.)
  double search_view_fraction = 0.8;
  /// ... and the node must be in straight sight (off only as a last resort, by the brain).
  bool search_needs_sight = true;
  double search_at_node_m = 0.5;
  /// The camera's range (world::CameraConfig, 5 m): how far the compared sweeps look.
  double camera_range_m = 5.0;
  /// How much less than a full turn a search-for's sweep turns. 0 (the default) is the
  /// paper's act: stop and rotate 360 degrees with the camera (the paper, section 3), which the
  /// mission's lower bound counts too. The camera's horizontal field of view (the amigobot's
  /// 60-degree lens, 1.047) still looks all around, since the camera sees half of it to
  /// either side when the turn starts and ends; it saved about 1 s per job in issue 5's
  /// bench (20 robots: 152.5 s against 157.1 over seeds 1-35, with keep_still_).
  double camera_fov_rad = 0.0;
  double track_distance_m = 1.5;    ///< track keeps this far behind the target
  double track_lost_after_s = 10.0;
  double face_tolerance_rad = 0.1;
};

class Act {
 public:
  virtual ~Act() = default;
  virtual ActStatus step(const ActInput& in, Drive& drive) = 0;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// The current state of the machine (tests and status messages).
  [[nodiscard]] virtual std::string_view phase() const = 0;
  /// Why the act failed, once it has (for the robot's log); empty otherwise.
  [[nodiscard]] virtual std::string_view failure() const { return {}; }
  /// Failed by stopping short of a search node without its camera view (a crowd round the
  /// node): the brain counts these per job, and each new try asks for less of the view.
  [[nodiscard]] virtual bool refused_view() const { return false; }
  /// An act that holds a place (a guard on its post) asked to clear another robot's way
  /// (make_way.hpp): it drives to `spot` and holds there. False: the act holds no place.
  virtual bool hold_at(const Eigen::Vector2d& /*spot*/) { return false; }
  /// The cells of the path the act drives along now, when it drives (make_way.hpp).
  [[nodiscard]] virtual const std::vector<Eigen::Vector2d>* planned_path() const { return nullptr; }
};

/// Plan, drive, replan when stuck (congestion), give up near the goal or after max_replans.
class GoTo final : public Act {
 public:
  enum class Phase : std::uint8_t { kPlanning, kDriving, kEvading, kArrived, kFailed };
  GoTo(const PathPlanner& planner, Eigen::Vector2d goal_m, ActParams params);
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "goto"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }
  [[nodiscard]] int replans() const { return replans_; }
  [[nodiscard]] const Eigen::Vector2d& goal() const { return goal_m_; }
  [[nodiscard]] std::string_view failure() const override { return failure_; }
  [[nodiscard]] const std::vector<Eigen::Vector2d>* planned_path() const override {
    return path_cells_.empty() ? nullptr : &path_cells_;
  }
  /// Arrived by giving up near enough (ActParams::near_enough_m), not at the goal.
  [[nodiscard]] bool stopped_short() const { return stopped_short_; }

 private:
  /// Stops; counts the goal reached when near enough and in sight, else fails for `why`.
  ActStatus give_up(const Eigen::Vector2d& here_m, double distance_m, Drive& drive, std::string_view why);

  const PathPlanner& planner_;
  Eigen::Vector2d goal_m_;
  ActParams params_;
  Phase phase_ = Phase::kPlanning;
  int replans_ = 0;
  Eigen::Vector2d progress_at_m_ = Eigen::Vector2d::Zero();
  double progress_s_ = 0.0;
  std::optional<double> bumped_since_s_;
  std::optional<double> deadline_s_;
  double evade_until_s_ = 0.0;
  int evasions_ = 0;
  std::string_view failure_;  ///< a string literal
  bool stopped_short_ = false;
  struct Bumped {
    PlanObstacle obstacle;
    double until_s;
    /// Bumped into where a body was remembered ActParams::bumps_before_long_way times: it
    /// did not move on, so the way round it is taken however long (see step).
    bool again = false;
  };
  std::vector<Bumped> bumped_into_;
  std::vector<Eigen::Vector2d> path_cells_;  ///< of the last plan
};

/// rotate(angle): turn in place by angle (sign = direction), measured on odometry.
class RotateAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kStarting, kTurning, kDone };
  RotateAct(double angle_rad, ActParams params) : angle_rad_(angle_rad), params_(params) {}
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "rotate"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }

 private:
  double angle_rad_;
  ActParams params_;
  Phase phase_ = Phase::kStarting;
  double last_yaw_ = 0.0;
  double turned_rad_ = 0.0;
  double started_s_ = 0.0;
};

/// search-for(robot, OOI, node): go to the node, stop, sweep 360 degrees with the camera.
class SearchForAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kTravelling, kSweeping, kDone, kFailed };
  SearchForAct(const PathPlanner& planner, Eigen::Vector2d node_m, ActParams params);
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "search-for"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }
  /// Where the OOI was seen during this act, if it was.
  [[nodiscard]] const std::optional<Eigen::Vector2d>& ooi_seen_m() const { return ooi_m_; }
  [[nodiscard]] const std::vector<Eigen::Vector2d>* planned_path() const override {
    return phase_ == Phase::kTravelling ? go_.planned_path() : nullptr;
  }
  /// True when the node was not reached and was swept from where the robot stopped.
  [[nodiscard]] bool swept_from_sight() const { return from_sight_; }
  /// True when the act failed because a sweep from where it stopped would not do.
  [[nodiscard]] bool refused_view() const override { return view_refused_; }
  /// Why a sweep short of the node was refused (for the robot's log), or the drive's failure.
  [[nodiscard]] std::string_view failure() const override {
    return view_refused_ ? "stopped short of the node, without its view" : go_.failure();
  }

 private:
  /// The drive stopped short of the node or failed: does a sweep from here see what one at
  /// the node would (ActParams::search_view_fraction)?
  [[nodiscard]] bool sweep_from_here_will_do(const Eigen::Vector2d& here_m) const;

  const PathPlanner& planner_;
  ActParams params_;
  GoTo go_;
  RotateAct sweep_;
  bool from_sight_ = false;
  bool view_refused_ = false;
  Phase phase_ = Phase::kTravelling;
  std::optional<Eigen::Vector2d> ooi_m_;
};

/// guard(agent, object) and replace(agent1, agent2): go to the post and stay. Both succeed
/// on arrival once (reached() turns true; the brain reports) and then keep running, holding
/// the post. A replace act also names the relieved guard.
/// Where a robot that stays put parks so that others can pass it: the wall side of where it
/// is (PathPlanner::wall_side_spot, within params.guard_park_shift_m); nullopt when it is
/// there already or parking is off.
std::optional<Eigen::Vector2d> parking_spot(const PathPlanner& planner, const Eigen::Vector2d& here_m,
                                            const ActParams& params);

class GuardAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kTravelling, kParking, kOnPost, kReporting, kBackToPost, kFailed };
  GuardAct(const PathPlanner& planner, Eigen::Vector2d post_m, ActParams params,
           std::optional<std::uint32_t> relieves = std::nullopt);
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override {
    return relieves_ ? "replace" : "guard";
  }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }
  [[nodiscard]] bool reached() const { return phase_ == Phase::kParking || phase_ == Phase::kOnPost; }
  [[nodiscard]] std::optional<std::uint32_t> relieves() const { return relieves_; }
  /// On the post (parked or parking): park at `spot` instead. Travelling: false.
  bool hold_at(const Eigen::Vector2d& spot) override;
  /// On the post: leave it for a drive toward `toward_m`, to report the arrival that nobody
  /// heard (RobotBrain::report_arrival); the spot held is kept to come back to. False when not
  /// on the post.
  bool leave_to_report(const Eigen::Vector2d& toward_m);
  /// Reporting: drive back to the spot held. False when not reporting.
  bool back_to_post();
  /// Reporting: when the drive toward the report's goal ended (there, or given up).
  [[nodiscard]] std::optional<double> report_drive_ended_s() const {
    return phase_ == Phase::kReporting ? report_ended_s_ : std::nullopt;
  }
  /// How many times the guard left its post to report.
  [[nodiscard]] int report_trips() const { return report_trips_; }
  [[nodiscard]] std::string_view failure() const override { return go_.failure(); }
  [[nodiscard]] const std::vector<Eigen::Vector2d>* planned_path() const override {
    if (phase_ == Phase::kTravelling) return go_.planned_path();
    if (phase_ == Phase::kReporting || phase_ == Phase::kBackToPost) return park_->planned_path();
    return nullptr;
  }

 private:
  const PathPlanner& planner_;
  ActParams params_;
  GoTo go_;
  /// After arrival: the short drive to the wall side of the post (PathPlanner::wall_side_spot),
  /// so a guard in a corridor does not block the robots still on their way to theirs.
  /// The report drive (kReporting) and the drive back (kBackToPost) too.
  std::optional<GoTo> park_;
  Phase phase_ = Phase::kTravelling;
  std::optional<std::uint32_t> relieves_;
  /// Where the guard stood on its post when it left to report.
  Eigen::Vector2d held_m_ = Eigen::Vector2d::Zero();
  std::optional<double> report_ended_s_;
  int report_trips_ = 0;
};

/// video(direction): face a direction and film (runs until the brain ends it).
class VideoAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kFacing, kFilming };
  VideoAct(double direction_rad, ActParams params) : direction_rad_(direction_rad), params_(params) {}
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "video"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }

 private:
  double direction_rad_;
  ActParams params_;
  Phase phase_ = Phase::kFacing;
};

/// track(object): follow a moving target the camera sees; turn in place to find it again;
/// fail when it stays out of sight for track_lost_after_s.
class TrackAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kLooking, kFollowing, kLost };
  TrackAct(std::uint32_t target, ActParams params) : target_(target), params_(params) {}
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "track"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }

 private:
  std::uint32_t target_;
  ActParams params_;
  Phase phase_ = Phase::kLooking;
  std::optional<double> last_seen_s_;
  std::optional<double> looking_since_s_;
};

/// search(room): search-for at each of the room's points in turn.
class SearchRoomAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kVisiting, kDone, kFailed };
  SearchRoomAct(const PathPlanner& planner, std::vector<Eigen::Vector2d> points_m, ActParams params);
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "search-room"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }
  [[nodiscard]] std::size_t visited() const { return next_; }

 private:
  const PathPlanner& planner_;
  std::vector<Eigen::Vector2d> points_m_;
  ActParams params_;
  std::unique_ptr<SearchForAct> current_;
  std::size_t next_ = 0;
  Phase phase_ = Phase::kVisiting;
};

/// Mapping is its own issue; the act hands over to a mapper behaviour that names frontier
/// goals, and drives to each.
class MapperBehaviour {
 public:
  virtual ~MapperBehaviour() = default;
  /// The next frontier to visit; nullopt when the map is done.
  virtual std::optional<Eigen::Vector2d> next_goal(const Pose2& pose) = 0;
};

class MapAct final : public Act {
 public:
  enum class Phase : std::uint8_t { kAsking, kTravelling, kDone };
  MapAct(const PathPlanner& planner, MapperBehaviour& mapper, ActParams params)
      : planner_(planner), mapper_(mapper), params_(params) {}
  ActStatus step(const ActInput& in, Drive& drive) override;
  [[nodiscard]] std::string_view name() const override { return "map"; }
  [[nodiscard]] std::string_view phase() const override;
  [[nodiscard]] Phase state() const { return phase_; }

 private:
  const PathPlanner& planner_;
  MapperBehaviour& mapper_;
  ActParams params_;
  std::unique_ptr<GoTo> go_;
  Phase phase_ = Phase::kAsking;
};

}  // namespace centibots::robot
