#include "mapper_runner.hpp"

#include <algorithm>
#include <map>

#include "centibots/common/map_io.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/common/radio_queue.hpp"
#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/mapping_messages.hpp"
#include "centibots/mapping/planner.hpp"

namespace centibots {

MapperRunnerConfig read_mapper_runner_config(const YAML::Node& root, ConfigErrors& errors) {
  MapperRunnerConfig c;
  ConfigReader r(root["mapper"], "mapper", errors);
  r.get("time_budget_s", c.time_budget_s);
  r.require(!c.time_budget_s || *c.time_budget_s > 0, "time_budget_s", "must be > 0 (or null)");
  r.get("battery_reserve", c.battery_reserve);
  r.require(c.battery_reserve >= 0 && c.battery_reserve < 1, "battery_reserve", "must be in [0, 1)");
  r.get("done_after_s", c.done_after_s);
  r.require(c.done_after_s >= 0, "done_after_s", "must be >= 0");
  r.get("view_period_s", c.view_period_s);
  r.require(c.view_period_s > 0, "view_period_s", "must be > 0");
  r.get("step_period_s", c.step_period_s);
  r.require(c.step_period_s > 0 && c.step_period_s <= 1.0, "step_period_s", "must be in (0, 1]");
  r.get("done_repeat_s", c.done_repeat_s);
  r.require(c.done_repeat_s > 0, "done_repeat_s", "must be > 0");
  r.get("return_home", c.return_home);
  int window = static_cast<int>(c.uplink.window);
  r.get("uplink_window", window);
  r.require(window >= 1 && window <= 256, "uplink_window", "must be in 1..256");
  c.uplink.window = static_cast<std::size_t>(std::clamp(window, 1, 256));
  r.get("ack_timeout_s", c.uplink.ack_timeout_s);
  r.require(c.uplink.ack_timeout_s > 0, "ack_timeout_s", "must be > 0");
  r.get("claim_ttl_s", c.behaviour.claim_ttl_s);
  r.require(c.behaviour.claim_ttl_s > 0, "claim_ttl_s", "must be > 0");
  r.get("replan_period_s", c.behaviour.replan_period_s);
  r.require(c.behaviour.replan_period_s > 0, "replan_period_s", "must be > 0");
  c.behaviour.time_budget_s = c.time_budget_s;
  return c;
}

namespace {

class MapperRunner {
 public:
  MapperRunner(ProcessContext& ctx, const MapperRunnerConfig& config, int robot_id, LinkedBody& body,
               radio::Radio& radio, mapping::LogOddsMap map, double start_s)
      : ctx_(ctx), config_(config), id_(static_cast<std::uint32_t>(robot_id)), body_(body), radio_(radio),
        map_(std::move(map)), behaviour_(id_, config.behaviour, start_s), uplink_(config.uplink) {
    radio_.on<mapping::ScanMessage>([this](const radio::Envelope&, const mapping::ScanMessage& s) {
      if (s.robot == id_) return;  // our own, relayed back by mistake: already fused
      if (auto r = map_.fuse(s); r && *r == mapping::FuseResult::kFused) {
        dirty_ = true;
        ++relayed_fused_;
      }
    });
    radio_.on<mapping::FrontierClaim>([this](const radio::Envelope&, const mapping::FrontierClaim& c) {
      if (c.robot != id_) claims_[c.robot] = c;
    });
    radio_.on<mapping::ScanAck>([this](const radio::Envelope&, const mapping::ScanAck& a) {
      if (a.robot == id_) uplink_.on_ack(a.sequences);
    });
    radio_.on<mapping::MapperDoneAck>([this](const radio::Envelope&, const mapping::MapperDoneAck& a) {
      if (a.robot != id_) return;
      if (a.complete && !done_acked_) ctx_.log().info("map_publisher has all {} scans: mapping over for this robot", scans_sent_);
      done_acked_ = done_acked_ || a.complete;
    });
  }

  void step(double now_s) {
    const auto s = body_.latest();
    if (!s) return;
    if (!home_) home_ = Eigen::Vector2d(s->x_m, s->y_m);
    const robot::BodyState state = body_.state();
    const mapping::MapperPose pose{s->x_m, s->y_m, s->yaw_rad};
    take_scan();
    for (const auto& scan : uplink_.to_send(now_s)) radio_.send(radio::kMapPublisherAddress, scan);
    if (!done_reason_) explore(now_s, pose, state);
    if (done_reason_) finish(now_s, pose);
  }

  void log_stats() {
    const auto u = uplink_.stats();
    ctx_.log().info("mapper {}: {} scans taken, {} acked, {} retransmitted, {} queued; {} relayed scans fused; {}",
                    id_, scans_sent_, u.acked, u.retransmitted, uplink_.queued() + uplink_.in_flight(), relayed_fused_,
                    done_reason_ ? "done: " + *done_reason_ : std::string("exploring"));
  }

 private:
  void take_scan() {
    const auto laser = body_.latest_laser();
    if (!laser || laser->stamp_s <= last_laser_s_) return;
    last_laser_s_ = laser->stamp_s;
    // The scan's own pose (odometry when sim_world's odometry is noisy, the truth otherwise).
    const mapping::MapperPose at{laser->x_m, laser->y_m, laser->yaw_rad};
    if (!behaviour_.wants_scan(at, laser->stamp_s)) return;
    auto msg = behaviour_.make_scan(at, laser->stamp_s, laser->angle_min_rad, laser->angle_increment_rad,
                                    laser->range_max_m, laser->ranges_m);
    ++scans_sent_;
    if (auto r = map_.fuse(msg); !r) {
      ctx_.log().warn("own scan {} not fused: {}", msg.sequence, r.error().to_string());
    }
    dirty_ = true;
    uplink_.push(std::move(msg));
  }

  std::vector<mapping::FrontierClaim> heard_claims() const {
    std::vector<mapping::FrontierClaim> out;
    out.reserve(claims_.size());
    for (const auto& [robot, c] : claims_) out.push_back(c);
    return out;
  }

  void rebuild_view(double now_s) {
    view_ = mapping::build_planning_view(map_.to_grid(), config_.behaviour);
    view_time_s_ = now_s;
    dirty_ = false;
  }

  void explore(double now_s, const mapping::MapperPose& pose, const robot::BodyState& state) {
    if (scans_sent_ == 0) return;  // nothing seen yet: every cell is unknown
    if (state.battery_level < config_.battery_reserve) {
      done_reason_ = "battery below reserve";
      return;
    }
    if (!behaviour_.needs_goal(now_s, pose, state.waypoints_done, view_ ? &view_->coarse : nullptr)) return;
    if (!view_ || (dirty_ && now_s - view_time_s_ >= config_.view_period_s)) rebuild_view(now_s);
    const auto d = behaviour_.decide(*view_, pose, now_s, heard_claims());
    switch (d.status) {
      case mapping::MapperStatus::kExploring:
        no_frontier_since_s_.reset();
        body_.follow(d.waypoints_m);
        if (d.claim) radio_.send(radio::kMapPublisherAddress, *d.claim);
        ctx_.log().debug("goal ({:.2f}, {:.2f}), {} waypoints", d.goal_m.x(), d.goal_m.y(), d.waypoints_m.size());
        break;
      case mapping::MapperStatus::kNoFrontier:
        body_.stop();
        if (!no_frontier_since_s_) {
          no_frontier_since_s_ = now_s;
          ctx_.log().info("no reachable frontier on the own map ({} frontiers); waiting {:.0f} s for the others' scans",
                          view_->frontiers.size(), config_.done_after_s);
        }
        if (now_s - *no_frontier_since_s_ >= config_.done_after_s) done_reason_ = "no reachable frontier";
        if (!done_reason_) rebuild_view(now_s);  // the next try sees the latest relayed scans
        break;
      case mapping::MapperStatus::kBudgetSpent:
        done_reason_ = "time budget spent";
        break;
    }
    if (done_reason_) ctx_.log().info("mapping ends for this robot at {:.1f} s: {}", now_s, *done_reason_);
  }

  void finish(double now_s, const mapping::MapperPose& pose) {
    if (!headed_home_) {
      headed_home_ = true;
      body_.stop();
      if (config_.return_home && home_) go_home(pose);
    }
    if (done_acked_ || !uplink_.idle() || now_s - last_done_sent_s_ < config_.done_repeat_s) return;
    last_done_sent_s_ = now_s;
    radio_.send(radio::kMapPublisherAddress, mapping::MapperDone{id_, scans_sent_, *done_reason_, now_s});
  }

  void go_home(const mapping::MapperPose& pose) {
    rebuild_view(0.0);
    const auto& g = view_->inflated;
    auto path = mapping::astar(g, g.cell_at({pose.x_m, pose.y_m}), g.cell_at(*home_), 5);
    if (!path) {
      ctx_.log().info("no path home on the own map: idling here");
      return;
    }
    body_.follow(mapping::thin_path(*path, config_.behaviour.waypoint_stride_m));
    ctx_.log().info("driving home to ({:.2f}, {:.2f})", home_->x(), home_->y());
  }

  ProcessContext& ctx_;
  const MapperRunnerConfig& config_;
  std::uint32_t id_;
  LinkedBody& body_;
  radio::Radio& radio_;
  mapping::LogOddsMap map_;
  mapping::MapperBehaviour behaviour_;
  mapping::ScanUplink uplink_;
  std::map<std::uint32_t, mapping::FrontierClaim> claims_;
  std::optional<mapping::PlanningView> view_;
  double view_time_s_ = -1e18;
  bool dirty_ = true;
  double last_laser_s_ = -1e18;
  std::uint32_t scans_sent_ = 0;
  std::uint64_t relayed_fused_ = 0;
  std::optional<double> no_frontier_since_s_;
  std::optional<std::string> done_reason_;
  std::optional<Eigen::Vector2d> home_;
  bool headed_home_ = false;
  bool done_acked_ = false;
  double last_done_sent_s_ = -1e18;
};

}  // namespace

int run_mapper(ProcessContext& ctx, const twin::MissionConfig& mission, int robot_id, LinkedBody& body,
               radio::Transport& transport) {
  ConfigErrors errors;
  const MapperRunnerConfig config = read_mapper_runner_config(ctx.config_root(), errors);
  if (!errors.empty()) {
    ctx.log().error("config: {}", errors.to_string());
    return 2;
  }
  // The building's extent is known (the site's outline), its content is not: the own map
  // takes the mission map's geometry and none of its cells, as the map_publisher does.
  const std::string file = twin::mission_map_file(mission);
  auto site = load_map_server(file);
  if (!site) {
    ctx.log().error("{}: {}", file, site.error().message);
    return 2;
  }
  mapping::LogOddsMap map(site->width(), site->height(), site->resolution_m(), site->origin_m());
  radio::QueuedTransport queued(transport);
  auto logger = ctx.logger();
  radio::Radio radio(queued, ctx.services_config().radio, [&ctx] { return ctx.clock().now_s(); },
                     [logger](const std::string& s) { logger->warn("{}", s); });
  MapperRunner runner(ctx, config, robot_id, body, radio, std::move(map), ctx.clock().now_s());
  ctx.log().info("robot {} mapping: own {}x{} map at {} m, scans to map_publisher", robot_id, site->width(),
                 site->height(), site->resolution_m());
  PeriodicTimer timer(ctx.clock(), config.step_period_s);
  WallClock wall;
  double next_stats_wall = wall.now_s() + 30.0;
  while (timer.wait(ctx.stop_flag())) {
    queued.pump();
    const auto s = body.latest();
    if (s && !s->alive) {
      ctx.log().info("body dead (battery {:.2f}): the mapper stops", s->battery_level);
      ctx.wait_for_stop();
      break;
    }
    runner.step(ctx.clock().now_s());
    if (wall.now_s() >= next_stats_wall) {
      next_stats_wall = wall.now_s() + 30.0;
      runner.log_stats();
    }
  }
  runner.log_stats();
  const auto st = radio.stats();
  ctx.log().info("radio: sent {} received {} refused {} dropped {}", st.sent, st.received,
                 st.refused_oversize + st.refused_rate + st.refused_transport,
                 st.dropped_malformed + st.dropped_unknown_kind + st.dropped_oversize);
  return 0;
}

}  // namespace centibots
