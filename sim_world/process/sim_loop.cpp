#include "sim_loop.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace centibots {

namespace {
using Steady = std::chrono::steady_clock;
/// While paused the loop still serves commands, hellos and radio frames at this period.
constexpr auto kPausedPoll = std::chrono::milliseconds(10);
/// True while `pid` runs on this host; a zombie (killed, not yet reaped) does not.
bool process_alive(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');
  if (paren == std::string::npos || paren + 2 >= text.size()) return false;
  const char state = text[paren + 2];
  return state != 'Z' && state != 'X';
}
double seconds_since(Steady::time_point t0) { return std::chrono::duration<double>(Steady::now() - t0).count(); }
}  // namespace

SimLoop::SimLoop(ProcessContext& ctx, SimWorldConfig config, std::unique_ptr<world::World> world)
    : ctx_(ctx), config_(std::move(config)), world_(std::move(world)), bodies_(ctx.participant()),
      relay_(ctx.participant(), config_.world.base_stations.front().id), clock_(ctx.participant()),
      control_(ctx.participant(), [this](const SimControlCommand& c) {
        std::lock_guard lock(control_mutex_);
        controls_.push_back(c);
      }) {}

std::deque<SimControlCommand> SimLoop::take_controls() {
  std::lock_guard lock(control_mutex_);
  std::deque<SimControlCommand> out;
  out.swap(controls_);
  return out;
}

void SimLoop::reanchor_pacing() {
  pace_wall0_ = Steady::now();
  pace_sim0_ = world_->time_s();
}

bool SimLoop::apply_control(const SimControlCommand& c) {
  switch (c.kind) {
    case SimControlCommand::Kind::kPause:
      if (world_->paused()) return false;
      world_->pause();
      ctx_.log().info("clock paused at sim {:.3f} s (tick {})", world_->time_s(), world_->tick());
      return true;
    case SimControlCommand::Kind::kResume:
      if (!world_->paused()) return false;
      world_->resume();
      reanchor_pacing();
      ctx_.log().info("clock resumed at sim {:.3f} s", world_->time_s());
      return true;
    case SimControlCommand::Kind::kSetFactor:
      config_.as_fast_as_possible = !c.real_time_factor.has_value();
      if (c.real_time_factor) config_.real_time_factor = *c.real_time_factor;
      reanchor_pacing();
      if (config_.as_fast_as_possible) {
        ctx_.log().info("clock now runs as fast as possible");
      } else {
        ctx_.log().info("clock now runs at real-time factor {}", config_.real_time_factor);
      }
      return true;
  }
  return false;
}

void SimLoop::on_robot_gone(int robot_id, std::optional<int> local_pid) {
  std::lock_guard lock(gone_mutex_);
  gone_.emplace_back(robot_id, local_pid);
}

void SimLoop::on_robot_joined(int robot_id) {
  std::lock_guard lock(gone_mutex_);
  if (suspects_.erase(robot_id) > 0) ctx_.log().info("robot {} is back in the registry", robot_id);
}

void SimLoop::handle_departures() {
  std::lock_guard lock(gone_mutex_);
  const auto kill_body = [&](int id, const char* why) {
    if (books_.contains(id) && world_->kill(static_cast<world::RobotId>(id))) {
      ctx_.log().info("robot {} {}: body stopped, radio dead", id, why);
    }
  };
  for (const auto& [id, pid] : gone_) {
    if (pid && process_alive(*pid)) {
      ctx_.log().warn("robot {} missed its lease but pid {} still runs: body kept", id, *pid);
      suspects_[id] = *pid;
    } else {
      suspects_.erase(id);
      kill_body(id, "left the registry");
    }
  }
  gone_.clear();
  if (suspects_.empty() || Steady::now() < next_suspect_check_) return;
  next_suspect_check_ = Steady::now() + std::chrono::seconds(1);
  for (auto it = suspects_.begin(); it != suspects_.end();) {
    if (process_alive(it->second)) {
      ++it;
      continue;
    }
    kill_body(it->first, "left the registry and its process ended");
    it = suspects_.erase(it);
  }
}

void SimLoop::apply(const BodyCommandIn& c) {
  const auto id = static_cast<world::RobotId>(c.robot_id);
  auto book = books_.find(c.robot_id);
  if (c.kind == BodyCommandIn::Kind::kHello) {
    if (book != books_.end()) return;  // hello is repeated until the first state arrives
    const auto type_it = config_.robot_types.find(c.robot_type.empty() ? "amigobot" : c.robot_type);
    if (type_it == config_.robot_types.end()) {
      ctx_.log().warn("robot {} asked for unknown robot type '{}': no body", c.robot_id, c.robot_type);
      return;
    }
    std::optional<world::Pose2d> pose;
    for (const auto& p : config_.start_poses) {
      if (p.robot_id == c.robot_id) pose = world::Pose2d{p.x_m, p.y_m, p.yaw_rad};
    }
    if (!pose) {
      auto rng = make_rng(ctx_.master_seed(), "sim_world.start", id);
      auto sampled = world_->sample_free_pose(type_it->second.radius_m, rng, world_->command_center_m(),
                                              config_.start_within_m);
      if (!sampled) {
        ctx_.log().warn("no free start pose for robot {}: {}", c.robot_id, sampled.error().message);
        return;
      }
      pose = *sampled;
    }
    auto added = world_->add_robot(id, type_it->second, *pose);
    if (!added) {
      ctx_.log().warn("robot {} not added: {}", c.robot_id, added.error().message);
      return;
    }
    books_[c.robot_id] = BodyBook{};
    bodies_.open(c.robot_id, type_it->second.laser.enabled);
    relay_.open(c.robot_id);
    ctx_.log().info("body {} ({}) at ({:.2f}, {:.2f})", c.robot_id, type_it->first, pose->x_m, pose->y_m);
    return;
  }
  if (book == books_.end()) return;  // commands before hello: ignored
  book->second.last_command = std::max(book->second.last_command, c.sequence_number);
  book->second.next_state_s = 0.0;  // acknowledge the command with a state at once
  switch (c.kind) {
    case BodyCommandIn::Kind::kVelocity: world_->set_velocity(id, {c.v_mps, c.w_radps}); break;
    case BodyCommandIn::Kind::kWaypoints: world_->set_waypoints(id, c.waypoints_m); break;
    case BodyCommandIn::Kind::kStop: world_->stop(id); break;
    case BodyCommandIn::Kind::kHello: break;
  }
}

void SimLoop::publish_bodies(bool force_all) {
  const double now = world_->time_s();
  const auto wall = Steady::now();
  for (auto& [robot_id, book] : books_) {
    const auto id = static_cast<world::RobotId>(robot_id);
    const auto state = world_->robot(id);
    if (!state) continue;
    const bool event = state->bumped != book.last_bumped || state->waypoints_done != book.last_done ||
                       state->alive != book.last_alive;
    // Periodic states are also bounded in wall time: far faster than real time, 0.5 sim
    // seconds would be thousands of samples per second per robot process.
    const bool periodic_due = now >= book.next_state_s &&
                              std::chrono::duration<double>(wall - book.last_publish_wall).count() >=
                                  config_.state_min_wall_period_s;
    // A body that has not moved since its last state (most of a crowd waiting at the start,
    // every idle robot of the discovery benchmark) is repeated only every state_still_period_s:
    // its state says nothing new, and 200 of them a second were a steady CPU cost (issue 2).
    const auto& op = state->odometry_pose;
    const bool still = std::abs(op.x_m - book.last_pose.x_m) < 1e-3 && std::abs(op.y_m - book.last_pose.y_m) < 1e-3 &&
                       std::abs(op.yaw_rad - book.last_pose.yaw_rad) < 1e-3;
    if (force_all || event || periodic_due) {
      states_.post(state->id, {*state, now, book.last_command});
      phases_.count_state();
      book.next_state_s = now + (still && !event ? config_.state_still_period_s : config_.state_period_s);
      book.last_pose = op;
      book.last_done = state->waypoints_done;
      book.last_alive = state->alive;
      book.last_bumped = state->bumped;
      book.last_publish_wall = wall;
    }
    if (!state->alive) continue;
    if (const auto* scan = world_->latest_laser(id); scan != nullptr && scan->stamp_s > book.last_laser_s) {
      bodies_.publish_laser(robot_id, *scan);
      phases_.count_laser();
      book.last_laser_s = scan->stamp_s;
    }
    // Camera frames go out only when they see something: a search needs the sighting, and
    // 200 robots' empty frames would be most of the traffic.
    if (const auto* cam = world_->latest_camera(id); cam != nullptr && cam->stamp_s > book.last_camera_s) {
      if (!cam->detections.empty()) {
        bodies_.publish_camera(robot_id, *cam);
        phases_.count_camera();
      }
      book.last_camera_s = cam->stamp_s;
    }
  }
}

void SimLoop::log_stats() {
  const auto relay = relay_.stats();
  const auto total = world_->radio().total_stats();
  ctx_.log().info(
      "sim {:.1f} s: {} bodies; radio sent {} delivered {} dropped {} (no route {}, channel full {}, loss {}, "
      "dead {}); relay in {} out {} malformed {} overloaded {}; bad body commands {}",
      world_->time_s(), books_.size(), total.frames_sent, total.frames_received, total.dropped_total(),
      total.dropped_by(world::DropReason::kNoRoute), total.dropped_by(world::DropReason::kChannelFull),
      total.dropped_by(world::DropReason::kLoss),
      total.dropped_by(world::DropReason::kSenderDead) + total.dropped_by(world::DropReason::kReceiverDead),
      relay.frames_in, relay.frames_out, relay.malformed, relay.dropped_overload, bodies_.malformed_commands());
  ctx_.log().info("{}; states written {} (coalesced {})", phases_.report_and_reset(), states_.written(),
                  states_.coalesced());
}

void SimLoop::run() {
  reanchor_pacing();
  auto last_clock = Steady::now() - std::chrono::seconds(1);
  double rtf_window_sim = world_->time_s();
  auto rtf_window_wall = Steady::now();
  double measured_rtf = 0.0;
  while (!ctx_.stop_requested()) {
    bool clock_changed = false;
    for (const auto& c : take_controls()) clock_changed = apply_control(c) || clock_changed;
    for (const auto& c : bodies_.take_commands()) apply(c);
    handle_departures();
    phases_.lap(PhaseTimer::kInputs);
    relay_.push_uplink(*world_);
    phases_.lap(PhaseTimer::kRadio);
    if (world_->step()) phases_.count_tick();  // does nothing while paused
    phases_.lap(PhaseTimer::kStep);
    relay_.deliver(*world_);
    phases_.lap(PhaseTimer::kRadio);
    publish_bodies(false);
    phases_.lap(PhaseTimer::kBodies);

    const double now = world_->time_s();
    if (now >= next_truth_s_ && seconds_since(last_truth_wall_) >= config_.ground_truth_min_wall_period_s) {
      if (bodies_.ground_truth_wanted()) bodies_.publish_ground_truth(world_->snapshot(true), world_->ooi());
      next_truth_s_ = now + config_.ground_truth_period_s;
      last_truth_wall_ = Steady::now();
    }
    phases_.lap(PhaseTimer::kTruth);
    if (now >= next_stats_s_ && seconds_since(last_stats_wall_) >= config_.stats_log_min_wall_period_s) {
      log_stats();
      next_stats_s_ = now + config_.stats_log_period_s;
      last_stats_wall_ = Steady::now();
    }
    const auto wall_now = Steady::now();
    if (world_->paused() || clock_changed) {
      // A pause is not a slow run: the measurement restarts when the clock runs again.
      measured_rtf = 0.0;
      rtf_window_sim = now;
      rtf_window_wall = wall_now;
    } else if (std::chrono::duration<double>(wall_now - rtf_window_wall).count() >= 1.0) {
      measured_rtf = (now - rtf_window_sim) / std::chrono::duration<double>(wall_now - rtf_window_wall).count();
      rtf_window_sim = now;
      rtf_window_wall = wall_now;
    }
    const double target = config_.as_fast_as_possible ? -1.0 : config_.real_time_factor;
    if (clock_changed ||
        std::chrono::duration<double>(wall_now - last_clock).count() >= config_.clock_period_wall_s) {
      // Paused, the measured factor is 0 (followers then do not extrapolate, they see paused).
      const double rtf = world_->paused() ? 0.0 : (measured_rtf > 0 ? measured_rtf : std::max(target, 1.0));
      clock_writer_.post(0, {now, rtf, target, world_->paused(), world_->tick()});
      last_clock = wall_now;
    }
    phases_.lap(PhaseTimer::kClock);
    if (world_->paused()) {
      std::this_thread::sleep_for(kPausedPoll);
    } else if (!config_.as_fast_as_possible) {
      // Pace against the last anchor, not tick by tick, so that late ticks are caught up.
      const double due_wall_s = (now - pace_sim0_) / config_.real_time_factor;
      const double ahead_s = due_wall_s - seconds_since(pace_wall0_);
      if (ahead_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(ahead_s, 0.1)));
    }
    phases_.lap(PhaseTimer::kPacing);
  }
  log_stats();
}

}  // namespace centibots
