#include "centibots/twin/twin.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <map>
#include <set>

#include "centibots/common/inflation.hpp"
#include "centibots/common/map_io.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/common/rng.hpp"
#include "centibots/dispatch/dispatcher.hpp"
#include "centibots/dispatch/hierarchy.hpp"
#include "centibots/dispatch/lower_bound.hpp"
#include "centibots/robot/brain.hpp"
#include "centibots/robot/planning_inflation.hpp"
#include "centibots/twin/commander.hpp"
#include "centibots/twin/dispatch_events.hpp"
#include "centibots/twin/tg_travel_cost.hpp"
#include "centibots/twin/world_body.hpp"
#include "centibots/twin/world_radio.hpp"
#include "centibots/twin/world_link_model.hpp"
#include "centibots/twin/spare_placements.hpp"

namespace centibots::twin {
namespace {

constexpr radio::RadioLimits kLimits{65000, 1000.0, 200.0};

struct RobotSlot {
  world::RobotId id = 0;
  std::unique_ptr<WorldBody> body;
  std::unique_ptr<radio::Transport> transport;
  std::unique_ptr<radio::Radio> radio;
  std::unique_ptr<robot::RobotBrain> brain;
  bool alive = true;
};

struct TeamSlot {
  dispatch::TeamId team = 0;
  std::unique_ptr<dispatch::Dispatcher> dispatcher;
  std::unique_ptr<radio::Transport> transport;
  std::unique_ptr<radio::Radio> radio;
  bool alive = true;
  std::optional<double> died_s;  ///< killed at; the commander hears of it a lease later
  bool death_handled = false;
};

/// A radio blackout in effect: robots inside the disc have dead radios until until_s.
struct Blackout {
  RadioBlackoutSpec area;
  double until_s = 0.0;
};

class Mission {
 public:
  Mission(const TwinConfig& c, std::unique_ptr<world::World> w, spare::Planner planner,
          const OccupancyGrid& grid)
      : c_(c), world_(std::move(w)), planner_(std::move(planner)),
        cost_(std::make_shared<TgTravelCost>(planner_)),
        path_planner_(inflate_obstacles(grid, robot::planning_inflation_m(robot_type_.radius_m))),
        hub_(*world_, world_->config().base_stations.front().id),
        placements_(planner_, world_->command_center_m(), c.seed) {}

  Expected<TwinResult, std::string> run();

 private:
  double now() const { return world_->time_s(); }
  Expected<bool, std::string> setup();
  void emit(TeamSlot& t, const std::vector<dispatch::Outgoing>& outs);
  void on_incoming(TeamSlot& t, const dispatch::Incoming& in);
  void add_jobs(const std::vector<dispatch::TeamJobs>& split);
  std::size_t occupied_posts() const;
  /// Ground truth: how many robots guard each guard post (TwinResult::guard_posts_held_truth).
  std::vector<std::size_t> guards_per_post() const;
  bool search_done_in_field() const;
  void check_deaths();
  void fire_due_failures(double t);
  void fire(const FailureSpec& f, std::size_t entry, double t);
  void kill_dispatcher(dispatch::TeamId team, double t);
  void handle_dead_dispatchers(double t);
  void update_blackouts(double t);
  void drain_batteries();
  void record_radio_load(double t);
  void write_timeline(double t, const char* what, const RobotSlot& r, std::optional<dispatch::JobId> job);
  RobotSlot* robot_slot(int id);

  TwinConfig c_;
  world::RobotTypeConfig robot_type_;
  std::unique_ptr<world::World> world_;
  spare::Planner planner_;
  std::shared_ptr<TgTravelCost> cost_;
  robot::PathPlanner path_planner_;
  WorldRadioHub hub_;
  SparePlacements placements_;
  MissionRecord record_;
  std::unique_ptr<Commander> commander_;
  std::unique_ptr<radio::Transport> commander_transport_;
  std::unique_ptr<radio::Radio> commander_radio_;
  std::vector<RobotSlot> robots_;
  std::vector<TeamSlot> teams_;
  std::set<dispatch::JobId> completed_;
  /// Jobs some robot has finished in the field (ground truth, heard by a dispatcher or not).
  std::set<dispatch::JobId> done_in_field_;
  DispatchEventRecorder dispatch_events_;
  std::size_t killed_ = 0;
  std::size_t dispatchers_killed_ = 0;
  std::size_t drained_ = 0;
  std::vector<FailureSpec> failures_;
  std::vector<bool> fired_;
  std::vector<std::string> not_honoured_;
  std::vector<Blackout> blackouts_;
  std::set<world::RobotId> blacked_out_;
  world::RadioStats last_radio_;
  std::uint64_t last_delivered_ = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> timeline_{nullptr, &std::fclose};
};

/// One row of the timeline CSV: the robot's brain mode, act and phase, where it is, its job
/// and how many radio hops link it to the base station now (-1: none).
void Mission::write_timeline(double t, const char* what, const RobotSlot& r,
                             std::optional<dispatch::JobId> job) {
  if (!timeline_) return;
  const auto p = r.body->state().odometry_pose;
  const auto hops = world_->radio().route_hops(r.id, world_->config().base_stations.front().id);
  const robot::Act* act = r.brain->act();
  if (!job && r.brain->job()) job = r.brain->job()->id;
  const Eigen::Vector2d cc = world_->command_center_m();
  const double from_start_m = cost_->between_m({cc.x(), cc.y()}, {p.x_m, p.y_m});
  auto& medium = world_->radio();
  const auto ix = medium.index_of(r.id);
  const int component = ix ? medium.connectivity().component(*ix) : -1;
  std::fprintf(timeline_.get(), "%.1f,%s,%u,%s,%s,%s,%.2f,%.2f,%d,%d,%u,%.1f,%d\n", t, what, r.id,
               std::string(r.brain->mode_name()).c_str(), act ? std::string(act->name()).c_str() : "",
               act ? std::string(act->phase()).c_str() : "", p.x_m, p.y_m,
               job ? static_cast<int>(*job) : -1, hops ? *hops : -1, r.brain->jobs_done(), from_start_m, component);
}

RobotSlot* Mission::robot_slot(int id) {
  for (auto& r : robots_)
    if (static_cast<int>(r.id) == id) return &r;
  return nullptr;
}

void Mission::fire_due_failures(double t) {
  for (std::size_t i = 0; i < failures_.size(); ++i) {
    if (fired_[i] || t < failures_[i].at_s) continue;
    fired_[i] = true;
    fire(failures_[i], i, t);
  }
}

void Mission::fire(const FailureSpec& f, std::size_t entry, double t) {
  std::vector<int> robot_ids;
  for (const auto& r : robots_) robot_ids.push_back(static_cast<int>(r.id));
  std::string detail = describe(f);
  if (f.kill && f.kill->role == "robot_agent") {
    const auto victims = choose_victims(f.kill->victims, robot_ids, c_.seed, entry);
    detail += ":";
    for (int id : victims) {
      if (world_->kill(static_cast<world::RobotId>(id))) ++killed_;
      detail += " " + std::to_string(id);
    }
  } else if (f.kill && f.kill->role == "dispatcher") {
    std::vector<int> team_ids;
    for (const auto& tm : teams_) team_ids.push_back(static_cast<int>(tm.team));
    const auto victims = choose_victims(f.kill->victims, team_ids, c_.seed, entry);
    detail += ":";
    for (int id : victims) {
      kill_dispatcher(static_cast<dispatch::TeamId>(id), t);
      detail += " " + std::to_string(id);
    }
  } else if (f.kill) {
    not_honoured_.push_back(detail + " (the twin has no " + f.kill->role + " to kill)");
    detail += " (not honoured by the twin)";
  } else if (f.drain_battery) {
    const auto victims = choose_victims(f.drain_battery->victims, robot_ids, c_.seed, entry);
    detail += ":";
    for (int id : victims) {
      auto* r = robot_slot(id);
      if (r == nullptr || !r->alive) continue;
      r->body->drain_to(f.drain_battery->to);
      ++drained_;
      detail += " " + std::to_string(id);
    }
    drain_batteries();
  } else if (f.radio_blackout) {
    blackouts_.push_back({*f.radio_blackout, t + f.radio_blackout->for_s});
    update_blackouts(t);
  }
  record_.add({t, EventKind::kFailure, {}, {}, {}, detail});
}

void Mission::kill_dispatcher(dispatch::TeamId team, double t) {
  for (auto& tm : teams_) {
    if (tm.team != team || !tm.alive) continue;
    tm.alive = false;
    tm.died_s = t;
    // Its radio goes with it: frames to its address are dropped from now on.
    tm.radio.reset();
    tm.transport.reset();
    ++dispatchers_killed_;
  }
}

void Mission::handle_dead_dispatchers(double t) {
  for (auto& tm : teams_) {
    if (tm.alive || tm.death_handled || !tm.died_s || t - *tm.died_s < c_.dispatcher_lease_s) continue;
    tm.death_handled = true;
    auto moved = commander_->dispatcher_died(tm.team);
    std::size_t n = 0;
    for (const auto& tj : moved) n += tj.jobs.size();
    record_.add({t, EventKind::kJobRequeued, {}, {}, tm.team,
                 "dispatcher died: " + std::to_string(n) + " jobs moved"});
    add_jobs(moved);
  }
}

/// Robots inside an active blackout disc get dead radios (no send, receive or relay); those
/// that leave it, or outlive it, get theirs back. A robot killed meanwhile stays dead.
void Mission::update_blackouts(double t) {
  std::erase_if(blackouts_, [t](const Blackout& b) { return t >= b.until_s; });
  std::set<world::RobotId> inside;
  for (const auto& r : robots_) {
    if (!r.alive) continue;
    const auto s = world_->robot(r.id);
    if (!s || !s->alive) continue;
    for (const auto& b : blackouts_)
      if (std::hypot(s->pose.x_m - b.area.x_m, s->pose.y_m - b.area.y_m) <= b.area.radius_m) inside.insert(r.id);
  }
  auto& medium = world_->radio();
  for (auto id : blacked_out_) {
    if (inside.count(id) != 0) continue;
    const auto s = world_->robot(id);
    if (const auto ix = medium.index_of(id); ix && s && s->alive) medium.set_alive(*ix, true);
  }
  for (auto id : inside)
    if (const auto ix = medium.index_of(id)) medium.set_alive(*ix, false);
  blacked_out_ = std::move(inside);
}

/// A drained battery that reaches empty kills its robot, as an empty world battery would.
void Mission::drain_batteries() {
  for (auto& r : robots_)
    if (r.alive && r.body->battery_level() <= 0.0) world_->kill(r.id);
}

void Mission::record_radio_load(double t) {
  const auto total = world_->radio().total_stats();
  const auto delivered = world_->radio().frames_delivered();
  record_.add({t, EventKind::kRadioLoad, {}, {}, {},
               "frames_sent=" + std::to_string(total.frames_sent - last_radio_.frames_sent) +
                   " bytes_sent=" + std::to_string(total.bytes_sent - last_radio_.bytes_sent) +
                   " frames_relayed=" + std::to_string(total.frames_relayed - last_radio_.frames_relayed) +
                   " bytes_relayed=" + std::to_string(total.bytes_relayed - last_radio_.bytes_relayed) +
                   " delivered=" + std::to_string(delivered - last_delivered_) +
                   " dropped=" + std::to_string(total.dropped_total() - last_radio_.dropped_total())});
  last_radio_ = total;
  last_delivered_ = delivered;
}

Expected<bool, std::string> Mission::setup() {
  if (c_.timeline_csv) {
    timeline_.reset(std::fopen(c_.timeline_csv->c_str(), "w"));
    if (!timeline_) return unexpected("cannot write the timeline " + *c_.timeline_csv);
    std::fputs("t_s,row,robot,mode,act,phase,x_m,y_m,job,hops_to_base,jobs_done,tg_from_start_m,radio_component\n", timeline_.get());
  }
  const Eigen::Vector2d cc = world_->command_center_m();
  const dispatch::Point2 start{cc.x(), cc.y()};
  std::vector<dispatch::TeamId> team_ids;
  for (int k = 0; k < c_.dispatchers; ++k) team_ids.push_back(static_cast<dispatch::TeamId>(k));
  const auto clock = [this] { return now(); };
  // The dispatchers lay their link chains by the world's radio rule on the known map.
  const auto link_model = std::make_shared<WorldLinkModel>(world_->walls(), world_->config().radio);
  for (auto team : team_ids) {
    dispatch::DispatcherConfig dc = c_.dispatcher.value_or(dispatch::DispatcherConfig{});
    dc.team = team;
    dc.mode = c_.mode;
    dc.strategy = c_.strategy;
    dc.start_m = start;
    dc.requeue_after_s = c_.requeue_after_s;
    dc.protect.enabled = c_.protect;
    // Far guards are out of range until the backbone is manned: do not take silence for death too soon.
    if (!c_.dispatcher) dc.protect.guard_silent_after_s = 60.0;
    TeamSlot t;
    t.team = team;
    t.dispatcher = std::make_unique<dispatch::Dispatcher>(dc, cost_);
    t.dispatcher->set_link_model(link_model);
    t.transport = hub_.attach(radio::kDispatcherBase + static_cast<int>(team));
    t.radio = std::make_unique<radio::Radio>(*t.transport, kLimits, clock);
    teams_.push_back(std::move(t));
  }
  for (auto& t : teams_) {
    robot::on_incoming(*t.radio, [this, &t](const radio::Envelope&, const dispatch::Incoming& in) {
      on_incoming(t, in);
    });
  }
  CommanderConfig cc_config;
  cc_config.teams = team_ids;
  cc_config.start_m = start;
  cc_config.protect = c_.protect;
  cc_config.protect_after_search = c_.protect_after_search;
  cc_config.guard_fraction = c_.guard_fraction;
  commander_ = std::make_unique<Commander>(cc_config, cost_, placements_, record_);
  commander_transport_ = hub_.attach(radio::kCommanderAddress);
  commander_radio_ = std::make_unique<radio::Radio>(*commander_transport_, kLimits, clock);
  commander_radio_->on<robot::OoiReport>([this](const radio::Envelope& e, const robot::OoiReport& r) {
    commander_->on_ooi_report(r.robot, r.position_m, now());
    commander_radio_->send(e.source, robot::OoiAck{r.robot});
  });
  // Robots start packed around the command center (paper: all in one room).
  auto rng = make_rng(c_.seed, "twin.start");
  const double within = 1.5 + 0.35 * std::sqrt(static_cast<double>(c_.robots));
  for (int i = 0; i < c_.robots; ++i) {
    const auto id = static_cast<world::RobotId>(i);
    auto pose = world_->sample_free_pose(robot_type_.radius_m + 0.05, rng, cc, within);
    if (!pose) return unexpected("no start pose for robot " + std::to_string(i) + ": " + pose.error().message);
    if (auto a = world_->add_robot(id, robot_type_, *pose); !a) return unexpected(a.error().message);
    RobotSlot r;
    r.id = id;
    r.body = std::make_unique<WorldBody>(*world_, id);
    r.transport = hub_.attach(static_cast<int>(id));
    r.radio = std::make_unique<radio::Radio>(*r.transport, kLimits, clock);
    robot::BrainConfig bc;
    bc.robot = id;
    bc.start_m = cc;
    bc.teams = team_ids;
    bc.preferred_team = dispatch::preferred_team(id, team_ids);
    bc.mode = c_.mode;
    bc.strategy = c_.strategy;
    bc.connectivity_wait_s = c_.connectivity_wait_s;
    bc.report_carry_after_s = c_.report_carry_after_s;
    bc.link_regain_after_s = c_.link_regain_after_s;
    bc.link_post_hold_s = c_.link_post_hold_s;
    bc.make_way.clearance_m = c_.make_way_clearance_m;
    r.brain = std::make_unique<robot::RobotBrain>(bc, path_planner_, cost_, *r.body, *r.body, *r.radio);
    if (c_.brain_events) {
      r.brain->set_event_log([this, id](const std::string& m) {
        std::fprintf(stderr, "%.1f robot %u: %s\n", now(), id, m.c_str());
      });
    }
    robots_.push_back(std::move(r));
    robots_.back().brain->set_job_done_hook([this, slot = robots_.size() - 1](const dispatch::Job& j) {
      done_in_field_.insert(j.id);
      write_timeline(now(), "done", robots_[slot], j.id);
    });
  }
  auto split = commander_->start_search(c_.robots, now());
  if (!split) return unexpected(split.error());
  add_jobs(*split);
  return true;
}

void Mission::add_jobs(const std::vector<dispatch::TeamJobs>& split) {
  for (const auto& tj : split)
    for (auto& t : teams_)
      if (t.team == tj.team && t.alive) {
        if (tj.robots) t.dispatcher->expect_robots(*tj.robots);
        t.dispatcher->add_jobs(tj.jobs);
      }
}

void Mission::on_incoming(TeamSlot& t, const dispatch::Incoming& in) {
  if (const auto* d = std::get_if<dispatch::JobDone>(&in)) {
    if (completed_.insert(d->job).second) {
      record_.add({now(), EventKind::kJobCompleted, d->robot, d->job, t.team, ""});
      commander_->on_completion(d->job);
    }
  }
  if (const auto* h = std::get_if<dispatch::PostHandover>(&in)) {
    if (completed_.insert(h->job).second) {
      record_.add({now(), EventKind::kJobCompleted, h->holder, h->job, t.team,
                   "news carried by robot " + std::to_string(h->robot)});
      commander_->on_completion(h->job);
    }
  }
  emit(t, t.dispatcher->handle(in, now()));
}

void Mission::emit(TeamSlot& t, const std::vector<dispatch::Outgoing>& outs) {
  dispatch_events_.record(record_, now(), t.team, outs);
  for (const auto& o : outs) robot::send_outgoing(*t.radio, o);
}

std::size_t Mission::occupied_posts() const {
  std::size_t n = 0;
  for (const auto& t : teams_)
    if (t.alive) n += t.dispatcher->guards().occupied_posts();
  return n;
}

std::vector<std::size_t> Mission::guards_per_post() const {
  const auto& posts = commander_->guard_jobs();
  std::vector<std::size_t> n(posts.size(), 0);
  // A guard stands within near_enough_m of its post (it may stop short in a crowd), parked up
  // to guard_park_shift_m aside; its post is the one its job is at (replace jobs copy it).
  const robot::ActParams acts;
  const double reach_m = acts.near_enough_m + acts.guard_park_shift_m + acts.goal_tolerance_m;
  for (const auto& r : robots_) {
    if (!r.alive || r.brain->mode() != robot::RobotBrain::Mode::kGuarding || !r.brain->job()) continue;
    const auto s = world_->robot(r.id);
    if (!s || !s->alive) continue;
    const auto& at = r.brain->job()->position_m;
    for (std::size_t i = 0; i < posts.size(); ++i) {
      const auto& p = posts[i].position_m;
      if (std::hypot(p.x_m - at.x_m, p.y_m - at.y_m) > 1e-6) continue;
      if (std::hypot(s->pose.x_m - p.x_m, s->pose.y_m - p.y_m) <= reach_m) ++n[i];
      break;
    }
  }
  return n;
}

bool Mission::search_done_in_field() const {
  const auto& jobs = commander_->search_jobs();
  if (jobs.empty()) return false;
  for (const auto& j : jobs)
    if (done_in_field_.count(j.id) == 0) return false;
  return true;
}

void Mission::check_deaths() {
  for (auto& r : robots_) {
    if (!r.alive) continue;
    const auto s = world_->robot(r.id);
    if (s && s->alive) continue;
    r.alive = false;
    record_.add({now(), EventKind::kRobotDeath, r.id, {}, {}, ""});
  }
}

Expected<TwinResult, std::string> Mission::run() {
  if (auto s = setup(); !s) return unexpected(s.error());
  if (c_.record_dir)
    if (auto st = record_.stream_to(*c_.record_dir); !st) return unexpected(st.error());
  failures_ = c_.failures;
  if (c_.kill_fraction) failures_.push_back(kill_fraction_at(*c_.kill_fraction, c_.kill_at_s));
  fired_.assign(failures_.size(), false);
  TwinResult result;
  const auto wall0 = std::chrono::steady_clock::now();
  std::optional<double> posts_full_s;
  double next_second_s = 0.0;
  while (now() < c_.max_sim_s) {
    world_->step();
    const double t = now();
    hub_.pump();
    fire_due_failures(t);
    for (auto& r : robots_)
      if (r.alive) r.brain->step(t);
    for (auto& team : teams_)
      if (team.alive) emit(team, team.dispatcher->tick(t));
    if (t < next_second_s) continue;
    next_second_s = t + 1.0;
    if (!blackouts_.empty() || !blacked_out_.empty()) update_blackouts(t);
    if (drained_ > 0) drain_batteries();
    check_deaths();
    handle_dead_dispatchers(t);
    if (c_.radio_load_events) record_radio_load(t);
    for (const auto& r : robots_)
      if (r.alive) write_timeline(t, "second", r, std::nullopt);
    int live = 0;
    for (const auto& r : robots_) live += r.alive ? 1 : 0;
    auto guards = commander_->tick(t, live);
    if (!guards) return unexpected(guards.error());
    add_jobs(*guards);
    if (!result.search_completion_s && commander_->search_complete()) result.search_completion_s = t;
    if (!result.search_done_in_field_s && search_done_in_field()) result.search_done_in_field_s = t;
    const bool search_done = result.search_completion_s.has_value();
    if (!c_.protect && search_done) break;
    if (c_.protect && search_done && !commander_->ooi()) break;  // nothing to protect
    const auto posts = commander_->guard_jobs().size();
    if (posts > 0 && occupied_posts() >= posts && !posts_full_s) posts_full_s = t;
    if (posts_full_s && t - *posts_full_s >= c_.protect_hold_s) break;
  }
  commander_->finish(now());
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  result.sim_time_s = now();
  result.protect_complete_s = posts_full_s;
  result.search_jobs = commander_->search_jobs().size();
  for (const auto& j : commander_->search_jobs()) result.search_jobs_done += completed_.count(j.id);
  result.guard_posts = commander_->guard_jobs().size();
  result.guard_posts_occupied = occupied_posts();
  for (std::size_t g : guards_per_post()) {
    result.guard_posts_held_truth += g >= 1 ? 1 : 0;
    result.guard_posts_doubled_truth += g >= 2 ? 1 : 0;
  }
  for (const auto& t : teams_) {
    result.replacements_created += t.dispatcher->stats().replacements_created;
    result.handovers_heard += t.dispatcher->stats().handovers_heard;
  }
  result.robots_killed = killed_;
  result.dispatchers_killed = dispatchers_killed_;
  result.batteries_drained = drained_;
  result.failures_not_honoured = not_honoured_;
  for (const auto& e : record_.events())
    if (e.kind == EventKind::kOoiFound && !result.ooi_found_s) result.ooi_found_s = e.time_s;
  result.robot_speed_mps = robot_type_.max_speed_mps;
  result.plans = path_planner_.plans();
  result.plan_failures = path_planner_.failures();
  std::map<std::string, int> modes;
  for (const auto& r : robots_) ++modes[r.alive ? std::string(r.brain->mode_name()) : "dead"];
  for (const auto& [m, n] : modes) result.final_modes += m + " " + std::to_string(n) + " ";
  for (const auto& r : robots_) {
    if (!r.alive || !r.brain->job() || !r.brain->act()) continue;
    const auto p = r.body->state().odometry_pose;
    result.final_modes += "| robot " + std::to_string(r.id) + " job " + std::to_string(r.brain->job()->id) +
                          " " + std::string(r.brain->act()->phase()) + " at " + std::to_string(p.x_m) +
                          "," + std::to_string(p.y_m) + " goal " + std::to_string(r.brain->job()->position_m.x_m) +
                          "," + std::to_string(r.brain->job()->position_m.y_m) + " ";
  }
  dispatch::LowerBoundInput lb{{world_->command_center_m().x(), world_->command_center_m().y()},
                               commander_->search_jobs(), static_cast<std::size_t>(c_.robots),
                               robot_type_.max_speed_mps, 2.0 * M_PI / robot::ActParams{}.rotate_rate_radps};
  if (const auto b = dispatch::mission_lower_bound(lb, *cost_)) result.lower_bound_s = b->bound_s;
  result.record = std::move(record_);
  return result;
}

}  // namespace

Expected<TwinResult, std::string> run_twin(const TwinConfig& config, const OccupancyGrid& grid) {
  if (config.robots < 1) return unexpected(std::string("twin.robots: must be >= 1"));
  if (config.dispatchers < 1) return unexpected(std::string("twin.dispatchers: must be >= 1"));
  ConfigErrors errors;
  validate_failures(config.failures, "mission.failures", errors);
  if (!errors.empty()) return unexpected(errors.to_string());
  world::World::Params params;
  params.grid = grid;
  params.config.congestion = config.congestion;
  if (config.radio_range_m) params.config.radio.range_m = *config.radio_range_m;
  params.master_seed = config.seed;
  auto w = world::World::create(params);
  if (!w) return unexpected("world: " + w.error().message);
  const Eigen::Vector2d cc = (*w)->command_center_m();
  auto planner = spare::Planner::create(grid, spare::SpareConfig{}, cc);
  if (!planner) return unexpected(std::string("spare: cannot build the TG"));
  Mission m(config, std::move(*w), std::move(*planner), grid);
  return m.run();
}

Expected<TwinResult, std::string> run_twin(const TwinConfig& config) {
  auto grid = load_map_server(config.map_yaml);
  if (!grid) return unexpected(config.map_yaml + ": " + grid.error().message);
  return run_twin(config, *grid);
}

}  // namespace centibots::twin
