#include "centibots/robot/acts.hpp"

#include <algorithm>
#include <cmath>

#include "centibots/robot/sweep_view.hpp"

namespace centibots::robot {
namespace {
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

/// search-for's camera sweep: all around, less what the camera sees at once (ActParams::
/// camera_fov_rad), never less than nothing.
double sweep_angle_rad(const ActParams& p) {
  return 2.0 * M_PI - std::clamp(p.camera_fov_rad, 0.0, 2.0 * M_PI);
}
}  // namespace

std::optional<Eigen::Vector2d> parking_spot(const PathPlanner& planner, const Eigen::Vector2d& here_m,
                                            const ActParams& params) {
  if (params.guard_park_shift_m <= 0.0) return std::nullopt;
  const auto spot = planner.wall_side_spot(here_m, params.guard_park_shift_m);
  if (!spot || (*spot - here_m).norm() <= params.goal_tolerance_m) return std::nullopt;
  return spot;
}

// ---- GoTo
GoTo::GoTo(const PathPlanner& planner, Eigen::Vector2d goal_m, ActParams params)
    : planner_(planner), goal_m_(std::move(goal_m)), params_(params) {}

std::string_view GoTo::phase() const {
  switch (phase_) {
    case Phase::kPlanning: return "planning";
    case Phase::kDriving: return "driving";
    case Phase::kEvading: return "evading";
    case Phase::kArrived: return "arrived";
    case Phase::kFailed: return "failed";
  }
  return "?";
}

ActStatus GoTo::give_up(const Eigen::Vector2d& here_m, double distance_m, Drive& drive, std::string_view why) {
  drive.stop();
  // Close enough, with nothing in between, counts as reached: a guard stands watch from
  // here; a search-for checks what its sweep from here would see.
  if (distance_m <= params_.near_enough_m && in_straight_sight(planner_, here_m, goal_m_)) {
    phase_ = Phase::kArrived;
    stopped_short_ = true;
    return ActStatus::kSucceeded;
  }
  phase_ = Phase::kFailed;
  failure_ = why;
  return ActStatus::kFailed;
}

ActStatus GoTo::step(const ActInput& in, Drive& drive) {
  const Eigen::Vector2d p = in.body.odometry_pose.position();
  const double d = (p - goal_m_).norm();
  if (phase_ == Phase::kArrived) return ActStatus::kSucceeded;
  if (phase_ == Phase::kFailed) return ActStatus::kFailed;
  if (d <= params_.goal_tolerance_m) {
    drive.stop();
    phase_ = Phase::kArrived;
    return ActStatus::kSucceeded;
  }
  if (phase_ == Phase::kPlanning) {
    std::erase_if(bumped_into_, [&](const Bumped& b) { return b.until_s <= in.now_s; });
    std::vector<PlanObstacle> avoid;
    for (const auto& b : bumped_into_) avoid.push_back(b.obstacle);
    auto path = planner_.plan(p, goal_m_, avoid);
    if (!avoid.empty()) {
      // Boxed in: the map's way. So too when keeping clear of the bodies bumped into means a
      // long way round (ours): they are robots, and a crowd moves on. Worth it is a detour no
      // longer than the drive for as long as the bumps are remembered (ActParams::
      // bump_memory_s): a guard passed in its corridor, another door of the room. In the
      // twin's protect stage (100 robots) robots jammed a few metres from the corridor they
      // were to take turned back through the start room, 40 to 60 m round, and held the last
      // posts long after the jam had cleared (seeds 1 and 4: the stage took 104 s, 58 and 70 s
      // without the long way round).
      // The direct way is planned only when it could be the shorter by more than that, and
      // not once it led into the same body again and again (ActParams::bumps_before_long_way):
      // that one stays where it is (a guard on its post in a corridor), and the direct way
      // would end in "jammed".
      const double detour_limit_m = params_.nominal_speed_mps * params_.bump_memory_s;
      const bool stays = std::any_of(bumped_into_.begin(), bumped_into_.end(),
                                     [](const Bumped& b) { return b.again; });
      if (!stays && (!path || path->length_m > planner_.shortest_possible_m(p, goal_m_) + detour_limit_m)) {
        auto direct = planner_.plan(p, goal_m_);
        if (direct && (!path || path->length_m > direct->length_m + detour_limit_m)) path = std::move(direct);
      }
    }
    if (!path) {
      return give_up(p, d, drive, "no path to the goal");
    }
    drive.follow(path->waypoints_m);
    path_cells_ = path->cells_m;
    if (!deadline_s_)
      deadline_s_ = in.now_s + 30.0 + params_.time_budget_factor * path->length_m / params_.nominal_speed_mps;
    phase_ = Phase::kDriving;
    progress_at_m_ = p;
    progress_s_ = in.now_s;
    return ActStatus::kRunning;
  }
  if (phase_ == Phase::kEvading) {
    if (in.now_s >= evade_until_s_) phase_ = Phase::kPlanning;
    return ActStatus::kRunning;
  }
  // Congestion: pressed against another body for a while, back off turning (alternate sides
  // so two robots nose to nose do not mirror each other forever), then replan.
  if (in.body.bumped) {
    if (!bumped_since_s_) bumped_since_s_ = in.now_s;
    if (in.now_s - *bumped_since_s_ > params_.evade_after_bumped_s) {
      bumped_since_s_.reset();
      if (evasions_ >= 2 * params_.max_replans) {  // a jam that does not clear: as if stuck
        return give_up(p, d, drive, "jammed: evasions did not clear the way");
      }
      ++evasions_;
      const double yaw = in.body.odometry_pose.yaw_rad;
      const Eigen::Vector2d ahead(std::cos(yaw), std::sin(yaw));
      const Eigen::Vector2d body_m = p + params_.bump_obstacle_ahead_m * ahead;
      const auto before = std::count_if(bumped_into_.begin(), bumped_into_.end(), [&](const Bumped& b) {
        return (b.obstacle.center_m - body_m).norm() <= b.obstacle.radius_m;
      });
      const bool again = params_.bumps_before_long_way > 0 && before >= params_.bumps_before_long_way;
      bumped_into_.push_back({{body_m, params_.bump_obstacle_radius_m}, in.now_s + params_.bump_memory_s, again});
      drive.velocity(-0.15, (evasions_ % 2 == 0 ? 1.0 : -1.0) * 0.8);
      evade_until_s_ = in.now_s + params_.evade_s;
      phase_ = Phase::kEvading;
      return ActStatus::kRunning;
    }
  } else {
    bumped_since_s_.reset();
  }
  // Driving. The body reached the last (snapped) waypoint: that is the goal as planned.
  if (in.body.waypoints_done) {
    drive.stop();
    phase_ = Phase::kArrived;
    return ActStatus::kSucceeded;
  }
  if (deadline_s_ && in.now_s > *deadline_s_) {
    return give_up(p, d, drive, "time budget spent");
  }
  if ((p - progress_at_m_).norm() > 0.3) {
    progress_at_m_ = p;
    progress_s_ = in.now_s;
  } else if (in.now_s - progress_s_ > params_.stuck_after_s) {
    // Stuck in a crowd or on a corner: replan from here; give up near the goal.
    if (d <= params_.near_enough_m || replans_ >= params_.max_replans) {
      return give_up(p, d, drive, "stuck: replans did not get it moving");
    }
    ++replans_;
    phase_ = Phase::kPlanning;
  }
  return ActStatus::kRunning;
}

// ---- RotateAct
std::string_view RotateAct::phase() const {
  switch (phase_) {
    case Phase::kStarting: return "starting";
    case Phase::kTurning: return "turning";
    case Phase::kDone: return "done";
  }
  return "?";
}

ActStatus RotateAct::step(const ActInput& in, Drive& drive) {
  const double yaw = in.body.odometry_pose.yaw_rad;
  if (phase_ == Phase::kDone) return ActStatus::kSucceeded;
  if (phase_ == Phase::kStarting) {
    last_yaw_ = yaw;
    started_s_ = in.now_s;
    phase_ = Phase::kTurning;
    drive.velocity(0.0, std::copysign(params_.rotate_rate_radps, angle_rad_));
    return ActStatus::kRunning;
  }
  turned_rad_ += wrap(yaw - last_yaw_);
  last_yaw_ = yaw;
  // A turn blocked by a neighbour's body ends after three times its duration: the camera
  // has seen what it could.
  const double limit_s = 3.0 * std::abs(angle_rad_) / params_.rotate_rate_radps;
  if (std::abs(turned_rad_) >= std::abs(angle_rad_) || in.now_s - started_s_ > limit_s) {
    drive.stop();
    phase_ = Phase::kDone;
    return ActStatus::kSucceeded;
  }
  drive.velocity(0.0, std::copysign(params_.rotate_rate_radps, angle_rad_));
  return ActStatus::kRunning;
}

// ---- SearchForAct
SearchForAct::SearchForAct(const PathPlanner& planner, Eigen::Vector2d node_m, ActParams params)
    : planner_(planner), params_(params), go_(planner, std::move(node_m), params), sweep_(sweep_angle_rad(params), params) {}

bool SearchForAct::sweep_from_here_will_do(const Eigen::Vector2d& here_m) const {
  if ((here_m - go_.goal()).norm() <= params_.search_at_node_m) return true;
  if (!params_.search_needs_sight) return true;
  if (!in_straight_sight(planner_, here_m, go_.goal())) return false;
  return params_.search_view_fraction <= 0.0 ||
         shared_sweep_view(planner_, here_m, go_.goal(), params_.camera_range_m) >= params_.search_view_fraction;
}

std::string_view SearchForAct::phase() const {
  switch (phase_) {
    case Phase::kTravelling: return "travelling";
    case Phase::kSweeping: return "sweeping";
    case Phase::kDone: return "done";
    case Phase::kFailed: return "failed";
  }
  return "?";
}

ActStatus SearchForAct::step(const ActInput& in, Drive& drive) {
  for (const auto& s : in.sightings)
    if (s.is_ooi && !ooi_m_) ooi_m_ = s.position_m;
  switch (phase_) {
    case Phase::kTravelling: {
      auto st = go_.step(in, drive);
      // Short of the node (a crowd, a blocked door) the sweep from here must stand in for the
      // one at the node, or the job goes back: a corridor sweep beside a room's wall is not
      // a search of the room.
      const bool short_of_node = st == ActStatus::kFailed || (st == ActStatus::kSucceeded && go_.stopped_short());
      const Eigen::Vector2d here = in.body.odometry_pose.position();
      if (short_of_node && (here - go_.goal()).norm() <= params_.camera_range_m) {
        const bool will_do = sweep_from_here_will_do(here);
        from_sight_ = will_do;
        view_refused_ = !will_do;
        st = will_do ? ActStatus::kSucceeded : ActStatus::kFailed;
      }
      if (st == ActStatus::kFailed) phase_ = Phase::kFailed;
      if (st == ActStatus::kSucceeded) {
        phase_ = Phase::kSweeping;
        sweep_.step(in, drive);  // starts the turn this tick
      }
      break;
    }
    case Phase::kSweeping:
      if (sweep_.step(in, drive) == ActStatus::kSucceeded) phase_ = Phase::kDone;
      break;
    case Phase::kDone:
    case Phase::kFailed: break;
  }
  if (phase_ == Phase::kDone) return ActStatus::kSucceeded;
  if (phase_ == Phase::kFailed) return ActStatus::kFailed;
  return ActStatus::kRunning;
}

// ---- GuardAct
GuardAct::GuardAct(const PathPlanner& planner, Eigen::Vector2d post_m, ActParams params,
                   std::optional<std::uint32_t> relieves)
    : planner_(planner), params_(params), go_(planner, std::move(post_m), params), relieves_(relieves) {}

std::string_view GuardAct::phase() const {
  switch (phase_) {
    case Phase::kTravelling: return "travelling";
    case Phase::kParking: return "parking";
    case Phase::kOnPost: return "on-post";
    case Phase::kReporting: return "reporting";
    case Phase::kBackToPost: return "back-to-post";
    case Phase::kFailed: return "failed";
  }
  return "?";
}

ActStatus GuardAct::step(const ActInput& in, Drive& drive) {
  if (phase_ == Phase::kTravelling) {
    const auto st = go_.step(in, drive);
    if (st == ActStatus::kFailed) phase_ = Phase::kFailed;
    if (st == ActStatus::kSucceeded) {
      phase_ = Phase::kOnPost;
      if (const auto spot = parking_spot(planner_, in.body.odometry_pose.position(), params_)) {
        park_.emplace(planner_, *spot, params_);
        phase_ = Phase::kParking;
      }
    }
  }
  // Parked or not, the guard is at its post: a blocked parking drive just stays where it is.
  // So too back from a report: blocked on the way, it guards from where it got to (the post's
  // guard is expected there, and a robot from elsewhere relieves only who it meets there).
  if ((phase_ == Phase::kParking || phase_ == Phase::kBackToPost) && park_->step(in, drive) != ActStatus::kRunning) {
    drive.stop();
    phase_ = Phase::kOnPost;
  }
  if (phase_ == Phase::kReporting && !report_ended_s_ && park_->step(in, drive) != ActStatus::kRunning) {
    drive.stop();
    report_ended_s_ = in.now_s;
  }
  // On post the guard stays: arrival is reported as success, and the act keeps holding; it
  // has arrived once and for all, away to report or not.
  if (phase_ == Phase::kFailed) return ActStatus::kFailed;
  return phase_ == Phase::kTravelling ? ActStatus::kRunning : ActStatus::kSucceeded;
}

bool GuardAct::leave_to_report(const Eigen::Vector2d& toward_m) {
  if (phase_ != Phase::kOnPost && phase_ != Phase::kParking) return false;
  held_m_ = park_ ? park_->goal() : go_.goal();  // its parking spot, or the post
  park_.emplace(planner_, toward_m, params_);
  phase_ = Phase::kReporting;
  report_ended_s_.reset();
  ++report_trips_;
  return true;
}

bool GuardAct::back_to_post() {
  if (phase_ != Phase::kReporting) return false;
  park_.emplace(planner_, held_m_, params_);
  phase_ = Phase::kBackToPost;
  return true;
}

bool GuardAct::hold_at(const Eigen::Vector2d& spot) {
  if (phase_ != Phase::kOnPost && phase_ != Phase::kParking) return false;
  park_.emplace(planner_, spot, params_);
  phase_ = Phase::kParking;
  return true;
}

// ---- VideoAct
std::string_view VideoAct::phase() const {
  return phase_ == Phase::kFacing ? "facing" : "filming";
}

ActStatus VideoAct::step(const ActInput& in, Drive& drive) {
  const double err = wrap(direction_rad_ - in.body.odometry_pose.yaw_rad);
  if (std::abs(err) <= params_.face_tolerance_rad) {
    if (phase_ == Phase::kFacing) drive.stop();
    phase_ = Phase::kFilming;
  } else {
    phase_ = Phase::kFacing;
    drive.velocity(0.0, std::copysign(params_.rotate_rate_radps, err));
  }
  return ActStatus::kRunning;
}

// ---- TrackAct
std::string_view TrackAct::phase() const {
  switch (phase_) {
    case Phase::kLooking: return "looking";
    case Phase::kFollowing: return "following";
    case Phase::kLost: return "lost";
  }
  return "?";
}

ActStatus TrackAct::step(const ActInput& in, Drive& drive) {
  if (phase_ == Phase::kLost) return ActStatus::kFailed;
  const Sighting* seen = nullptr;
  for (const auto& s : in.sightings)
    if (s.target == target_) seen = &s;
  if (seen != nullptr) {
    phase_ = Phase::kFollowing;
    last_seen_s_ = in.now_s;
    looking_since_s_.reset();
    const double range = (seen->position_m - in.body.odometry_pose.position()).norm();
    const double v = range > params_.track_distance_m ? 0.5 : 0.0;
    drive.velocity(v, 1.5 * seen->bearing_rad);
    return ActStatus::kRunning;
  }
  if (!looking_since_s_) looking_since_s_ = in.now_s;
  phase_ = Phase::kLooking;
  if (in.now_s - *looking_since_s_ > params_.track_lost_after_s) {
    drive.stop();
    phase_ = Phase::kLost;
    return ActStatus::kFailed;
  }
  drive.velocity(0.0, params_.rotate_rate_radps);
  return ActStatus::kRunning;
}

// ---- SearchRoomAct
SearchRoomAct::SearchRoomAct(const PathPlanner& planner, std::vector<Eigen::Vector2d> points_m,
                             ActParams params)
    : planner_(planner), points_m_(std::move(points_m)), params_(params) {}

std::string_view SearchRoomAct::phase() const {
  switch (phase_) {
    case Phase::kVisiting: return "visiting";
    case Phase::kDone: return "done";
    case Phase::kFailed: return "failed";
  }
  return "?";
}

ActStatus SearchRoomAct::step(const ActInput& in, Drive& drive) {
  if (phase_ == Phase::kVisiting) {
    if (next_ >= points_m_.size()) {
      phase_ = Phase::kDone;
    } else {
      if (!current_) current_ = std::make_unique<SearchForAct>(planner_, points_m_[next_], params_);
      const auto st = current_->step(in, drive);
      if (st == ActStatus::kFailed) phase_ = Phase::kFailed;
      if (st == ActStatus::kSucceeded) {
        current_.reset();
        if (++next_ >= points_m_.size()) phase_ = Phase::kDone;
      }
    }
  }
  if (phase_ == Phase::kDone) return ActStatus::kSucceeded;
  return phase_ == Phase::kFailed ? ActStatus::kFailed : ActStatus::kRunning;
}

// ---- MapAct
std::string_view MapAct::phase() const {
  switch (phase_) {
    case Phase::kAsking: return "asking";
    case Phase::kTravelling: return "travelling";
    case Phase::kDone: return "done";
  }
  return "?";
}

ActStatus MapAct::step(const ActInput& in, Drive& drive) {
  if (phase_ == Phase::kAsking) {
    const auto goal = mapper_.next_goal(in.body.odometry_pose);
    if (!goal) {
      drive.stop();
      phase_ = Phase::kDone;
      return ActStatus::kSucceeded;
    }
    go_ = std::make_unique<GoTo>(planner_, *goal, params_);
    phase_ = Phase::kTravelling;
  }
  if (phase_ == Phase::kTravelling) {
    // A frontier that cannot be reached is skipped: the mapper picks another.
    if (go_->step(in, drive) != ActStatus::kRunning) phase_ = Phase::kAsking;
  }
  return phase_ == Phase::kDone ? ActStatus::kSucceeded : ActStatus::kRunning;
}

}  // namespace centibots::robot
