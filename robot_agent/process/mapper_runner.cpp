#include "mapper_runner.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "centibots/common/map_io.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/common/radio_queue.hpp"
#include "centibots/mapping/home_trail.hpp"
#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/mapping_messages.hpp"
#include "centibots/mapping/planner.hpp"
#include "centibots/mapping/scan_sync.hpp"
#include "centibots/mapping/teammate_mask.hpp"
#include "centibots/mapping/wedge_watch.hpp"
#include "centibots/robot/make_way.hpp"
#include "centibots/robot/messages.hpp"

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
  r.get("explore_after", c.explore_after);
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
  r.get("sync_period_s", c.sync_period_s);
  r.require(c.sync_period_s > 0, "sync_period_s", "must be > 0");
  int batch = static_cast<int>(c.sync_max_scans);
  r.get("sync_max_scans", batch);
  r.require(batch >= 1 && batch <= 1000, "sync_max_scans", "must be in 1..1000");
  c.sync_max_scans = static_cast<std::size_t>(std::clamp(batch, 1, 1000));
  r.get("teammate_mask_margin_m", c.teammate_mask_margin_m);
  r.require(!c.teammate_mask_margin_m || *c.teammate_mask_margin_m >= 0, "teammate_mask_margin_m",
            "must be >= 0 (or null)");
  r.get("teammate_pose_max_age_s", c.teammate_pose_max_age_s);
  r.require(c.teammate_pose_max_age_s > 0, "teammate_pose_max_age_s", "must be > 0");
  r.get("teammate_max_speed_mps", c.teammate_max_speed_mps);
  r.require(c.teammate_max_speed_mps > 0, "teammate_max_speed_mps", "must be > 0");
  c.behaviour.time_budget_s = c.time_budget_s;
  return c;
}

namespace {

class MapperRunner {
 public:
  MapperRunner(ProcessContext& ctx, const MapperRunnerConfig& config, int robot_id, LinkedBody& body,
               radio::Radio& radio, const radio::RadioLimits& radio_limits, mapping::LogOddsMap map, double start_s)
      : ctx_(ctx), config_(config), id_(static_cast<std::uint32_t>(robot_id)), body_(body), radio_(radio),
        map_(std::move(map)), behaviour_(id_, config.behaviour, start_s), uplink_(config.uplink),
        max_body_bytes_(radio_limits.max_body_bytes), teammates_(teammate_pose_params(config)) {
    radio_.on<mapping::ScanMessage>([this](const radio::Envelope&, const mapping::ScanMessage& s) { on_other_scan(s); });
    radio_.on<mapping::ScanBatch>([this](const radio::Envelope& e, const mapping::ScanBatch& b) {
      learn_peer(e.source);
      for (const auto& s : b.scans) on_other_scan(s);
    });
    radio_.on<mapping::ScanDigest>([this](const radio::Envelope& e, const mapping::ScanDigest& d) { on_digest(e.source, d); });
    radio_.on<mapping::FrontierClaim>([this](const radio::Envelope& e, const mapping::FrontierClaim& c) {
      learn_peer(e.source);
      if (c.robot == id_) return;
      learn_peer(static_cast<int>(c.robot));
      claims_[c.robot] = c;
    });
    radio_.on<mapping::ScanAck>([this](const radio::Envelope&, const mapping::ScanAck& a) {
      if (a.robot == id_) uplink_.on_ack(a.sequences);
    });
    radio_.on<mapping::MapperDoneAck>([this](const radio::Envelope&, const mapping::MapperDoneAck& a) {
      if (a.robot != id_) return;
      if (a.complete && !done_acked_) ctx_.log().info("map_publisher has all {} scans: mapping over for this robot", scans_sent_);
      done_acked_ = done_acked_ || a.complete;
      if (a.mapping_over) on_final();
    });
  }

  /// The map_publisher said the map is final: mapping is over for the whole team.
  [[nodiscard]] bool map_final() const { return map_final_; }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& home() const { return home_; }

  void step(double now_s) {
    const auto s = body_.latest();
    if (!s) return;
    if (!home_) home_ = Eigen::Vector2d(s->x_m, s->y_m);
    const robot::BodyState state = body_.state();
    const mapping::MapperPose pose{s->x_m, s->y_m, s->yaw_rad};
    trail_.record({pose.x_m, pose.y_m});
    take_scan();
    for (const auto& scan : uplink_.to_send(now_s)) radio_.send(radio::kMapPublisherAddress, scan);
    if (now_s >= next_sync_s_) {
      next_sync_s_ = now_s + config_.sync_period_s;
      send_digests();
    }
    if (!done_reason_) explore(now_s, pose, state);
    if (done_reason_) finish(now_s, pose);
  }

  void log_stats() {
    const auto u = uplink_.stats();
    ctx_.log().info("mapper {}: {} scans taken, {} acked, {} retransmitted, {} queued; {} scans of {} peers fused, "
                    "{} held, {} handed on; {} goals, {} without frontier, {} back-offs; {} beams on teammates masked; {}",
                    id_, scans_sent_, u.acked, u.retransmitted, uplink_.queued() + uplink_.in_flight(), others_fused_,
                    peers_.size(), store_.size(), handed_on_, goals_, no_frontier_decisions_, backoffs_, masked_beams_,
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
    std::vector<float> ranges = laser->ranges_m;
    if (config_.teammate_mask_margin_m) {
      masked_beams_ += mapping::mask_teammates(ranges, {at.x_m, at.y_m}, at.yaw_rad, laser->angle_min_rad,
                                               laser->angle_increment_rad, teammates_.discs(laser->stamp_s));
    }
    auto msg = behaviour_.make_scan(at, laser->stamp_s, laser->angle_min_rad, laser->angle_increment_rad,
                                    laser->range_max_m, ranges);
    ++scans_sent_;
    if (auto r = map_.fuse(msg); !r) {
      ctx_.log().warn("own scan {} not fused: {}", msg.sequence, r.error().to_string());
    }
    stood_on(msg);
    dirty_ = true;
    store_.add(msg);
    uplink_.push(std::move(msg));
  }

  /// A scan of another mapper (a batch from a peer or the map_publisher): kept to hand on,
  /// fused into the own map, so this robot plans on what the team has seen.
  void on_other_scan(const mapping::ScanMessage& s) {
    if (s.robot == id_ || !store_.add(s)) return;
    learn_peer(static_cast<int>(s.robot));
    teammates_.heard(s.robot, {s.x_m, s.y_m}, s.stamp_s, ctx_.clock().now_s());
    if (auto r = map_.fuse(s); r && *r == mapping::FuseResult::kFused) {
      dirty_ = true;
      ++others_fused_;
    }
    stood_on(s);
  }

  /// Where a mapper took a scan is free ground on the own map, whatever lasers saw of its
  /// body there (LogOddsMap::mark_stood_on, as map_publisher does): two mappers meeting on
  /// the way home each had the other fused as a wall, and found no path home (CI, 2026-12-17).
  void stood_on(const mapping::ScanMessage& s) {
    if (map_.mark_body({s.x_m, s.y_m}, config_.behaviour.robot_radius_m) > 0) dirty_ = true;
  }

  /// Robots that map (their claims, scans or digests were heard): the digest exchange and
  /// the claims go to them directly, over whatever multi-hop route the mesh has.
  void learn_peer(int address) {
    if (address < 0 || address >= radio::kCommandCenterBase || address == static_cast<int>(id_)) return;
    if (peers_.insert(address).second) ctx_.log().info("peer mapper {} heard", address);
  }

  void send_digests() {
    const mapping::ScanDigest d = store_.digest();
    radio_.send(radio::kMapPublisherAddress, d);
    for (int p : peers_) radio_.send(p, d);
  }

  /// Answers a digest with the scans its sender lacks. The map_publisher gets the own scans
  /// through the acknowledged uplink, so only the others' scans this robot carries go there.
  void on_digest(int from, const mapping::ScanDigest& d) {
    const bool publisher = from == radio::kMapPublisherAddress;
    if (publisher && d.final) on_final();
    learn_peer(from);
    auto scans = store_.missing(d, config_.sync_max_scans, publisher ? std::optional<std::uint32_t>(id_) : std::nullopt);
    handed_on_ += scans.size();
    for (const auto& b : mapping::pack_batches(std::move(scans), max_body_bytes_)) radio_.send(from, b);
  }

  void on_final() {
    if (map_final_) return;
    map_final_ = true;
    ctx_.log().info("map_publisher says the map is final");
    if (!done_reason_) {
      done_reason_ = "the map is final";
      ctx_.log().info("mapping ends for this robot: {}", *done_reason_);
    }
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
    if (wedged(now_s, pose, behaviour_.status() == mapping::MapperStatus::kExploring && behaviour_.goal())) return;
    if (!force_decision_ && !behaviour_.needs_goal(now_s, pose, state.waypoints_done, view_ ? &view_->coarse : nullptr))
      return;
    force_decision_ = false;
    if (!view_ || (dirty_ && now_s - view_time_s_ >= config_.view_period_s)) rebuild_view(now_s);
    const auto d = behaviour_.decide(*view_, pose, now_s, heard_claims());
    switch (d.status) {
      case mapping::MapperStatus::kExploring:
        no_frontier_since_s_.reset();
        follow(d.waypoints_m);
        ++goals_;
        if (d.claim) {
          radio_.send(radio::kMapPublisherAddress, *d.claim);
          for (int p : peers_) radio_.send(p, *d.claim);
        }
        ctx_.log().debug("goal ({:.2f}, {:.2f}) from ({:.2f}, {:.2f}), {} waypoints; {} frontiers on a view of {:.0f} s",
                         d.goal_m.x(), d.goal_m.y(), pose.x_m, pose.y_m, d.waypoints_m.size(), view_->frontiers.size(),
                         view_time_s_);
        break;
      case mapping::MapperStatus::kNoFrontier:
        ++no_frontier_decisions_;
        ctx_.log().debug("no reachable frontier from ({:.2f}, {:.2f}): {} frontiers on the view", pose.x_m, pose.y_m,
                         view_->frontiers.size());
        // Turn in place while waiting: the own laser sweeps round, and its misses clear what
        // boxes the robot in on the map — mostly a teammate's laser seeing this robot's body
        // (sim_world's laser sees robots), fused as a wall around where it stands. Stopped,
        // it took one keyframe per 5 s and gave up first. Turning never collides (a disc).
        body_.velocity(0.0, kSearchTurnRadps);
        if (!no_frontier_since_s_) {
          no_frontier_since_s_ = now_s;
          ctx_.log().info("no reachable frontier on the own map ({} frontiers); waiting {:.0f} s for the others' scans",
                          view_->frontiers.size(), config_.done_after_s);
        }
        if (now_s - *no_frontier_since_s_ >= config_.done_after_s) done_reason_ = "no reachable frontier";
        if (!done_reason_) rebuild_view(now_s);  // the next try sees the latest relayed scans
        break;
      case mapping::MapperStatus::kWaiting:
        // Only frontiers a teammate is on its way to see are left: stay here (turning, as
        // above) rather than follow it, and choose again at the next re-plan.
        no_frontier_since_s_.reset();
        body_.velocity(0.0, kSearchTurnRadps);
        ctx_.log().debug("waiting at ({:.2f}, {:.2f}): the {} frontiers left are the teammates'", pose.x_m, pose.y_m,
                         view_->frontiers.size());
        break;
      case mapping::MapperStatus::kBudgetSpent:
        done_reason_ = "time budget spent";
        break;
    }
    if (done_reason_) ctx_.log().info("mapping ends for this robot at {:.1f} s: {}", now_s, *done_reason_);
  }

  /// Wedged on its way (mapping::WedgeWatch): back off a little, asking the robots around to
  /// make way, then choose again (force_decision_). True while backing off.
  bool wedged(double now_s, const mapping::MapperPose& pose, bool driving) {
    const Eigen::Vector2d p(pose.x_m, pose.y_m);
    switch (wedge_.step(now_s, p, driving)) {
      case mapping::WedgeWatch::Step::kFree: return false;
      case mapping::WedgeWatch::Step::kBackingOff: return true;
      case mapping::WedgeWatch::Step::kBackedOff: force_decision_ = true; return false;
      case mapping::WedgeWatch::Step::kBackOffNow: break;
    }
    ++backoffs_;
    ctx_.log().info("wedged at ({:.2f}, {:.2f}) for {:.0f} s: backing off", p.x(), p.y(), wedge_.stuck_for_s());
    ask_to_make_way(p);
    body_.velocity(-wedge_.params().backoff_mps, 0.0);
    return true;
  }

  void finish(double now_s, const mapping::MapperPose& pose) {
    if (!headed_home_) {
      headed_home_ = true;
      body_.stop();
    }
    // Home is in radio range of the base, where the scans still held get through. No path
    // on the map yet (boxed in, as above): turn on the spot and try again. Wedged on the way
    // (seen once in a test run, its 1500 scans kept out of range): back off, plan again.
    if (home_path_set_ && home_ && !map_final_) {
      const bool away = (Eigen::Vector2d(pose.x_m, pose.y_m) - *home_).norm() > kHomeReachedM;
      if (wedged(now_s, pose, away)) return;
      if (force_decision_) {
        force_decision_ = false;
        home_path_set_ = false;
        next_home_try_s_ = now_s;
      }
    }
    // On the trail back, a plan home on the map is looked for again every kHomeRetryS and
    // taken when one appears (the map keeps growing, parked robots move off).
    const bool retry_on_trail = home_path_set_ && on_trail_;
    if (config_.return_home && home_ && !map_final_ && (!home_path_set_ || retry_on_trail) &&
        now_s >= next_home_try_s_) {
      next_home_try_s_ = now_s + kHomeRetryS;
      const bool set = go_home(pose, retry_on_trail);
      home_path_set_ = home_path_set_ || set;
      if (!home_path_set_) body_.velocity(0.0, kSearchTurnRadps);
    }
    if (done_acked_ || map_final_ || !uplink_.idle() || now_s - last_done_sent_s_ < config_.done_repeat_s) return;
    last_done_sent_s_ = now_s;
    radio_.send(radio::kMapPublisherAddress, mapping::MapperDone{id_, scans_sent_, *done_reason_, now_s});
  }

  void follow(std::vector<Eigen::Vector2d> waypoints_m) {
    body_.follow(waypoints_m);
    path_m_ = std::move(waypoints_m);
  }

  /// Wedged on its way: the idle explorers around it (94 of them wait in the start room while
  /// the mappers map) move off the next metres of its path, as they do for an explorer
  /// (robot/make_way.hpp). A mapper once spent the whole mapping stage wedged among them.
  void ask_to_make_way(const Eigen::Vector2d& here_m) {
    robot::MakeWay m;
    m.robot = id_;
    for (const auto& q : robot::way_ahead(&path_m_, here_m, robot::MakeWayParams{})) m.way_m.push_back({q.x(), q.y()});
    radio_.send(radio::kNeighbours, m);
  }

  /// Sets the way home (mapping::plan_home): a plan on the inflated map, else at the body's
  /// own radius (a mapper that squeezed in to a frontier squeezes out again), each to home or,
  /// home blocked by the robots parked round it, the nearest free cell reachable next to it;
  /// else back along the own trail. `on_trail_only_plans`: already on the trail, only a plan
  /// on the map replaces it. False when nothing was set.
  bool go_home(const mapping::MapperPose& pose, bool on_trail_only_plans) {
    rebuild_view(0.0);
    const mapping::HomePlan plan = mapping::plan_home(*view_, {pose.x_m, pose.y_m}, *home_, trail_);
    const bool on_trail = plan.route == mapping::HomeRoute::kTrailJoined || plan.route == mapping::HomeRoute::kTrail;
    if (on_trail_only_plans && (on_trail || plan.route == mapping::HomeRoute::kNone)) return false;
    if (plan.route == mapping::HomeRoute::kNone) {
      if (home_tries_++ == 0)
        ctx_.log().info("no path home on the own map and no trail: turning here and trying again every {:.0f} s",
                        kHomeRetryS);
      return false;
    }
    follow(mapping::thin_path(plan.path_m, config_.behaviour.waypoint_stride_m));
    // Logged when the way home changes (its kind, or its goal by half a metre), not on every
    // re-plan: a mapper waiting near a blocked home re-plans every few seconds (the 100-robot
    // run of 2026-12-21 logged "home is not free" every ~8.5 s for minutes).
    const bool new_goal = !last_home_goal_ || (plan.goal_m - *last_home_goal_).norm() > 0.5;
    if (plan.route != last_home_route_ || (!on_trail && new_goal)) {
      const double off_m = (plan.goal_m - *home_).norm();
      if (plan.route == mapping::HomeRoute::kTrailJoined) {
        ctx_.log().info("no path home on the own map: driving back along the own trail ({} poses), joining it at "
                        "({:.2f}, {:.2f})", trail_.points().size(), plan.joined_at_m.x(), plan.joined_at_m.y());
      } else if (plan.route == mapping::HomeRoute::kTrail) {
        ctx_.log().info("no path home on the own map, and none to the own trail: driving the own trail back from "
                        "here ({} poses)", trail_.points().size());
      } else if (off_m > 0) {
        ctx_.log().info("home ({:.2f}, {:.2f}) is not free on the own map: driving to ({:.2f}, {:.2f}), {:.2f} m off "
                        "it, by {}", home_->x(), home_->y(), plan.goal_m.x(), plan.goal_m.y(), off_m,
                        mapping::to_string(plan.route));
      } else {
        ctx_.log().info("driving home to ({:.2f}, {:.2f}) by {}", home_->x(), home_->y(), mapping::to_string(plan.route));
      }
    }
    last_home_route_ = plan.route;
    last_home_goal_ = plan.goal_m;
    on_trail_ = on_trail;
    return true;
  }

  /// Turn rate while no frontier or no path home is found (rad/s).
  static constexpr double kSearchTurnRadps = 0.6;
  /// How often a path home is looked for again (sim seconds).
  static constexpr double kHomeRetryS = 10.0;
  static constexpr double kHomeReachedM = 1.0;

  static mapping::TeammatePoseParams teammate_pose_params(const MapperRunnerConfig& c) {
    mapping::TeammatePoseParams p;
    p.body_radius_m = c.behaviour.robot_radius_m;
    p.margin_m = c.teammate_mask_margin_m.value_or(0.0);
    p.keyframe_travel_m = c.behaviour.scan_min_travel_m;
    p.max_speed_mps = c.teammate_max_speed_mps;
    p.max_age_s = c.teammate_pose_max_age_s;
    return p;
  }

  ProcessContext& ctx_;
  const MapperRunnerConfig& config_;
  std::uint32_t id_;
  LinkedBody& body_;
  radio::Radio& radio_;
  mapping::LogOddsMap map_;
  mapping::MapperBehaviour behaviour_;
  mapping::ScanUplink uplink_;
  std::size_t max_body_bytes_;
  /// where the other mappers are, from their scans: their bodies are masked out of the own
  /// scans before those are fused and sent
  mapping::TeammatePoses teammates_;
  std::uint64_t masked_beams_ = 0;
  mapping::ScanStore store_;
  std::set<int> peers_;
  double next_sync_s_ = -1e18;
  bool map_final_ = false;
  std::uint64_t handed_on_ = 0;
  std::uint64_t goals_ = 0;
  std::uint64_t no_frontier_decisions_ = 0;
  std::map<std::uint32_t, mapping::FrontierClaim> claims_;
  std::optional<mapping::PlanningView> view_;
  double view_time_s_ = -1e18;
  bool dirty_ = true;
  double last_laser_s_ = -1e18;
  std::uint32_t scans_sent_ = 0;
  std::uint64_t others_fused_ = 0;
  std::optional<double> no_frontier_since_s_;
  std::optional<std::string> done_reason_;
  std::optional<Eigen::Vector2d> home_;
  bool headed_home_ = false;
  bool home_path_set_ = false;
  double next_home_try_s_ = -1e18;
  int home_tries_ = 0;
  /// the robot's own poses from home on: a way home it has driven (mapping::HomeTrail)
  mapping::HomeTrail trail_;
  mapping::HomeRoute last_home_route_ = mapping::HomeRoute::kNone;
  std::optional<Eigen::Vector2d> last_home_goal_;  ///< the goal of the way home last logged
  /// the way home being followed is (part of) the trail
  bool on_trail_ = false;
  mapping::WedgeWatch wedge_;
  /// the waypoints the body follows now (the way idle robots are asked to clear)
  std::vector<Eigen::Vector2d> path_m_;
  bool force_decision_ = false;
  std::uint64_t backoffs_ = 0;
  bool done_acked_ = false;
  double last_done_sent_s_ = -1e18;
};

}  // namespace

MapperExit run_mapper(ProcessContext& ctx, const twin::MissionConfig& mission, int robot_id, LinkedBody& body,
                      radio::Transport& transport) {
  MapperExit exit;
  ConfigErrors errors;
  const MapperRunnerConfig config = read_mapper_runner_config(ctx.config_root(), errors);
  if (!errors.empty()) {
    ctx.log().error("config: {}", errors.to_string());
    exit.status = 2;
    return exit;
  }
  // The building's extent is known (the site's outline), its content is not: the own map
  // takes the mission map's geometry and none of its cells, as the map_publisher does.
  const std::string file = twin::mission_map_file(mission);
  auto site = load_map_server(file);
  if (!site) {
    ctx.log().error("{}: {}", file, site.error().message);
    exit.status = 2;
    return exit;
  }
  mapping::LogOddsMap map(site->width(), site->height(), site->resolution_m(), site->origin_m());
  radio::QueuedTransport queued(transport);
  auto logger = ctx.logger();
  radio::Radio radio(queued, ctx.services_config().radio, [&ctx] { return ctx.clock().now_s(); },
                     [logger](const std::string& s) { logger->warn("{}", s); });
  MapperRunner runner(ctx, config, robot_id, body, radio, ctx.services_config().radio, std::move(map),
                      ctx.clock().now_s());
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
    if (runner.map_final() && config.explore_after) {
      exit.explore_next = true;
      exit.home_m = runner.home();
      break;
    }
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
  return exit;
}

}  // namespace centibots
