#include "sim_loop.hpp"

#include <chrono>
#include <thread>

namespace centibots {

namespace {
using Steady = std::chrono::steady_clock;
double seconds_since(Steady::time_point t0) { return std::chrono::duration<double>(Steady::now() - t0).count(); }
}  // namespace

SimLoop::SimLoop(ProcessContext& ctx, SimWorldConfig config, std::unique_ptr<world::World> world)
    : ctx_(ctx), config_(std::move(config)), world_(std::move(world)), bodies_(ctx.participant()),
      relay_(ctx.participant(), config_.world.base_stations.front().id), clock_(ctx.participant()) {}

void SimLoop::on_robot_gone(int robot_id) {
  std::lock_guard lock(gone_mutex_);
  gone_.push_back(robot_id);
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
  for (auto& [robot_id, book] : books_) {
    const auto id = static_cast<world::RobotId>(robot_id);
    const auto state = world_->robot(id);
    if (!state) continue;
    const bool event = state->bumped != book.last_bumped || state->waypoints_done != book.last_done ||
                       state->alive != book.last_alive;
    // Periodic states are also bounded in wall time: far faster than real time, 0.5 sim
    // seconds would be thousands of samples per second per robot process.
    const auto wall = Steady::now();
    const bool periodic_due = now >= book.next_state_s &&
                              std::chrono::duration<double>(wall - book.last_publish_wall).count() >=
                                  config_.state_min_wall_period_s;
    if (force_all || event || periodic_due) {
      bodies_.publish_state(*state, now, book.last_command);
      book.next_state_s = now + config_.state_period_s;
      book.last_done = state->waypoints_done;
      book.last_alive = state->alive;
      book.last_bumped = state->bumped;
      book.last_publish_wall = wall;
    }
    if (!state->alive) continue;
    if (const auto* scan = world_->latest_laser(id); scan != nullptr && scan->stamp_s > book.last_laser_s) {
      bodies_.publish_laser(robot_id, *scan);
      book.last_laser_s = scan->stamp_s;
    }
    // Camera frames go out only when they see something: a search needs the sighting, and
    // 200 robots' empty frames would be most of the traffic.
    if (const auto* cam = world_->latest_camera(id); cam != nullptr && cam->stamp_s > book.last_camera_s) {
      if (!cam->detections.empty()) bodies_.publish_camera(robot_id, *cam);
      book.last_camera_s = cam->stamp_s;
    }
  }
}

void SimLoop::log_stats() {
  const auto relay = relay_.stats();
  const auto total = world_->radio().total_stats();
  ctx_.log().info(
      "sim {:.1f} s: {} bodies; radio sent {} delivered {} dropped {} (no route {}, channel full {}, loss {}, "
      "dead {}); relay in {} out {} malformed {}; bad body commands {}",
      world_->time_s(), books_.size(), total.frames_sent, total.frames_received, total.dropped_total(),
      total.dropped_by(world::DropReason::kNoRoute), total.dropped_by(world::DropReason::kChannelFull),
      total.dropped_by(world::DropReason::kLoss),
      total.dropped_by(world::DropReason::kSenderDead) + total.dropped_by(world::DropReason::kReceiverDead),
      relay.frames_in, relay.frames_out, relay.malformed, bodies_.malformed_commands());
}

void SimLoop::run() {
  const auto wall0 = Steady::now();
  const double sim0 = world_->time_s();
  auto last_clock = Steady::now() - std::chrono::seconds(1);
  double rtf_window_sim = sim0;
  auto rtf_window_wall = Steady::now();
  double measured_rtf = 0.0;
  const double target = config_.as_fast_as_possible ? -1.0 : config_.real_time_factor;
  while (!ctx_.stop_requested()) {
    for (const auto& c : bodies_.take_commands()) apply(c);
    {
      std::lock_guard lock(gone_mutex_);
      for (int id : gone_) {
        if (books_.contains(id) && world_->kill(static_cast<world::RobotId>(id))) {
          ctx_.log().info("robot {} left the registry: body stopped, radio dead", id);
        }
      }
      gone_.clear();
    }
    relay_.push_uplink(*world_);
    world_->step();
    relay_.deliver(*world_);
    publish_bodies(false);

    const double now = world_->time_s();
    if (now >= next_truth_s_) {
      bodies_.publish_ground_truth(world_->snapshot(true), world_->ooi());
      next_truth_s_ = now + config_.ground_truth_period_s;
    }
    if (now >= next_stats_s_) {
      log_stats();
      next_stats_s_ = now + config_.stats_log_period_s;
    }
    const auto wall_now = Steady::now();
    if (std::chrono::duration<double>(wall_now - rtf_window_wall).count() >= 1.0) {
      measured_rtf = (now - rtf_window_sim) / std::chrono::duration<double>(wall_now - rtf_window_wall).count();
      rtf_window_sim = now;
      rtf_window_wall = wall_now;
    }
    if (std::chrono::duration<double>(wall_now - last_clock).count() >= config_.clock_period_wall_s) {
      clock_.publish(now, measured_rtf > 0 ? measured_rtf : std::max(target, 1.0), target, world_->paused(),
                     world_->tick());
      last_clock = wall_now;
    }
    if (!config_.as_fast_as_possible) {
      // Pace against the start, not tick by tick, so that late ticks are caught up.
      const double due_wall_s = (now - sim0) / config_.real_time_factor;
      const double ahead_s = due_wall_s - seconds_since(wall0);
      if (ahead_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(ahead_s, 0.1)));
    }
  }
  log_stats();
}

}  // namespace centibots
