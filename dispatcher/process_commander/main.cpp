// commander: the command center (paper section 4) as a process. It waits for the robots,
// asks the spare service for the search placement, splits the jobs among the team
// dispatchers and keeps each dispatcher's list until that dispatcher reports it; it hears
// completions from the dispatchers' reports, the OOI report over the radio, starts the
// protect stage, hands a dead dispatcher's unfinished jobs to the others, prints a progress
// line, and streams the run record (record_files.hpp) as the mission goes.
#include <chrono>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/robot/messages.hpp"
#include "centibots/services/base_radios.hpp"
#include "centibots/services/base_service.hpp"
#include "centibots/spare/planner.hpp"
#include "centibots/twin/commander.hpp"
#include "centibots/twin/map_fetch.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/tg_travel_cost.hpp"
#include "mapping_stage.hpp"
#include "record_files.hpp"
#include "service_placements.hpp"

namespace {
using namespace centibots;

constexpr double kTickS = 0.2;
constexpr double kResendJobsS = 2.0;
constexpr double kProgressWallS = 5.0;

struct TeamState {
  std::vector<dispatch::Job> jobs;  ///< everything given to this team so far
  std::optional<std::uint32_t> robots;  ///< the robots expected to prefer it (TeamJobs::robots)
  std::optional<twin::DispatcherReport> report;
  double last_sent_s = -1e9;
  bool seen = false;  ///< its dispatcher was in the registry once
  bool dead = false;
};

class CommandCenter {
 public:
  CommandCenter(ProcessContext& ctx, const twin::MissionConfig& mission, BaseRadios& radios,
                ServiceRegistry& registry, std::shared_ptr<const dispatch::TravelCost> cost,
                dispatch::Point2 cc, twin::MissionRecord& record)
      : ctx_(ctx), mission_(mission), radios_(radios), registry_(registry), cost_(std::move(cost)),
        placements_(radios.wired(), [&ctx] { return ctx.clock().now_s(); }), record_(record),
        files_(mission.record_dir) {
    twin::CommanderConfig c;
    for (int t = 0; t < mission.dispatchers; ++t) c.teams.push_back(static_cast<dispatch::TeamId>(t));
    c.start_m = cc;
    c.protect = mission.protect;
    c.protect_after_search = mission.protect_after_search;
    c.guard_fraction = mission.guard_fraction;
    for (auto t : c.teams) teams_[t];
    commander_ = std::make_unique<twin::Commander>(c, cost_, placements_, record_);
    radios_.wired().on<twin::DispatcherReport>(
        [this](const radio::Envelope&, const twin::DispatcherReport& r) { on_report(r); });
    // Robot status is for the dispatchers (paper 4.2); the commander counts robots from the
    // registry, so it only takes note that it heard one.
    radios_.radio().on<robot::RobotStatusMsg>([this](const radio::Envelope&, const robot::RobotStatusMsg&) {
      ++status_heard_;
    });
    radios_.radio().on<robot::OoiReport>([this](const radio::Envelope& e, const robot::OoiReport& r) {
      if (commander_->on_ooi_report(r.robot, r.position_m, now()))
        ctx_.log().info("OOI reported by robot {} at ({:.2f}, {:.2f})", r.robot, r.position_m.x_m, r.position_m.y_m);
      radios_.radio().send(e.source, robot::OoiAck{r.robot});
    });
  }

  int run() {
    PeriodicTimer timer(ctx_.clock(), kTickS);
    double next_second_s = 0.0;
    while (timer.wait(ctx_.stop_flag())) {
      radios_.pump();
      const double t = now();
      if (t < next_second_s) continue;
      next_second_s = t + 1.0;
      if (!every_second(t)) break;
    }
    if (!finished_) finish("stopped");
    ctx_.wait_for_stop();
    return 0;
  }

 private:
  double now() const { return ctx_.clock().now_s(); }

  /// false once the mission is over.
  bool every_second(double t) {
    poll_registry();
    if (!search_started_ && !try_start_search(t)) return true;
    if (auto guards = commander_->tick(t, static_cast<int>(live_robots_)); guards) {
      add_jobs(*guards);
      if (!guards->empty())
        if (auto e = files_.write_json("guard_posts.json", RecordFiles::jobs_json(commander_->guard_jobs())))
          ctx_.log().error("{}", *e);
    } else if (!ServicePlacements::is_pending(guards.error())) {
      ctx_.log().error("protect stage: {}", guards.error());
    }
    if (!search_done_s_ && commander_->search_complete()) {
      search_done_s_ = t;
      ctx_.log().info("search complete at {:.1f} s: {} jobs", t, commander_->search_jobs().size());
    }
    send_team_jobs(t);
    const std::size_t posts = commander_->guard_jobs().size();
    const std::size_t occupied = occupied_posts();
    if (posts > 0 && occupied >= posts && !posts_full_s_) {
      posts_full_s_ = t;
      ctx_.log().info("every guard post occupied at {:.1f} s ({} posts)", t, posts);
    }
    if (posts_full_s_ && occupied < posts) posts_full_s_.reset();  // a guard died: not held
    progress(t, occupied);
    const char* over = nullptr;
    if (search_done_s_ && !mission_.protect) over = "search complete";
    else if (search_done_s_ && !commander_->ooi()) over = "search complete, no OOI";
    else if (posts_full_s_ && t - *posts_full_s_ >= mission_.protect_hold_s) over = "protect held";
    else if (t >= mission_.max_sim_s) over = "max_sim_s reached";
    if (over == nullptr) return true;
    finish(over);
    return false;
  }

  bool try_start_search(double t) {
    if (!start_wait_from_s_) start_wait_from_s_ = t;
    const std::size_t want = static_cast<std::size_t>(mission_.wait_for_robots.value_or(1));
    const bool timed_out = t - *start_wait_from_s_ >= mission_.start_timeout_s;
    if (live_robots_ < want && !timed_out) return false;
    if (live_robots_ == 0) return false;
    const int robots = mission_.robots.value_or(static_cast<int>(live_robots_));
    auto split = commander_->start_search(robots, t);
    if (!split) {
      if (!ServicePlacements::is_pending(split.error())) ctx_.log().error("search stage: {}", split.error());
      return false;
    }
    search_started_ = true;
    ctx_.log().info("search stage at {:.1f} s: {} jobs for {} robots ({} registered) among {} teams", t,
                    commander_->search_jobs().size(), robots, live_robots_, teams_.size());
    add_jobs(*split);
    if (auto e = files_.write_json("search_jobs.json", RecordFiles::jobs_json(commander_->search_jobs())))
      ctx_.log().error("{}", *e);
    return true;
  }

  void add_jobs(const std::vector<dispatch::TeamJobs>& split) {
    for (const auto& tj : split) {
      auto& team = teams_[tj.team];
      team.jobs.insert(team.jobs.end(), tj.jobs.begin(), tj.jobs.end());
      if (tj.robots) team.robots = static_cast<std::uint32_t>(*tj.robots);  // a hand-over's: not known
      team.last_sent_s = -1e9;  // send at once
    }
  }

  void send_team_jobs(double t) {
    for (auto& [id, team] : teams_) {
      if (team.dead || team.jobs.empty()) continue;
      const bool known = team.report && team.report->jobs_known >= team.jobs.size();
      if (known || t - team.last_sent_s < kResendJobsS) continue;
      team.last_sent_s = t;
      radios_.wired().send(radio::kDispatcherBase + static_cast<int>(id), twin::TeamJobList{id, team.jobs, team.robots});
    }
  }

  void on_report(const twin::DispatcherReport& r) {
    auto it = teams_.find(r.team);
    if (it == teams_.end() || it->second.dead) return;
    it->second.report = r;
    for (auto job : r.completed) {
      if (!completed_.insert(job).second) continue;
      record_.add({now(), twin::EventKind::kJobCompleted, {}, job, r.team, ""});
      commander_->on_completion(job);
    }
  }

  void poll_registry() {
    std::size_t robots = 0;
    std::set<dispatch::TeamId> live_teams;
    std::set<int> live_robot_ids;
    for (const auto& e : registry_.list()) {
      if (e.info.kind == "robot_agent") {
        ++robots;
        live_robot_ids.insert(e.info.id);
      } else if (e.info.kind == "dispatcher" && e.info.team >= 0) {
        live_teams.insert(static_cast<dispatch::TeamId>(e.info.team));
      }
    }
    for (int id : known_robots_)
      if (live_robot_ids.count(id) == 0) {
        record_.add({now(), twin::EventKind::kRobotDeath, static_cast<std::uint32_t>(id), {}, {}, "left the registry"});
        ++robots_lost_;
      }
    known_robots_ = live_robot_ids;
    live_robots_ = robots;
    for (auto& [id, team] : teams_) {
      const bool live = live_teams.count(id) != 0;
      if (live) team.seen = true;
      if (team.seen && !live && !team.dead) dispatcher_died(id);
    }
  }

  void dispatcher_died(dispatch::TeamId team) {
    teams_[team].dead = true;
    ++dispatchers_lost_;
    auto moved = commander_->dispatcher_died(team);
    std::size_t n = 0;
    for (const auto& tj : moved) n += tj.jobs.size();
    ctx_.log().warn("team {} dispatcher left the registry: {} unfinished jobs go to the other teams", team, n);
    record_.add({now(), twin::EventKind::kJobRequeued, {}, {}, team, "dispatcher died: " + std::to_string(n) + " jobs moved"});
    add_jobs(moved);
  }

  std::size_t occupied_posts() const {
    std::size_t n = 0;
    for (const auto& [id, team] : teams_)
      if (!team.dead && team.report) n += team.report->guard_posts_occupied;
    return n;
  }

  std::string stage_name() const {
    if (finished_) return "done";
    if (!search_started_) return "waiting";
    return commander_->stage() == twin::Commander::Stage::kSearch ? "search" : "protect";
  }

  void progress(double t, std::size_t occupied) {
    const std::size_t total = commander_->search_jobs().size();
    std::size_t done = 0;
    for (const auto& j : commander_->search_jobs()) done += completed_.count(j.id);
    const double wall = WallClock{}.now_s();
    if (wall < next_progress_wall_s_) return;
    const double rtf = last_progress_wall_s_ > 0 ? (t - last_progress_sim_s_) / (wall - last_progress_wall_s_) : 0.0;
    last_progress_wall_s_ = wall;
    last_progress_sim_s_ = t;
    next_progress_wall_s_ = wall + kProgressWallS;
    ctx_.log().info("progress: stage {} | search jobs {}/{} | guard posts {}/{} | robots {} | sim {:.1f} s | rtf {:.1f}",
                    stage_name(), done, total, occupied, commander_->guard_jobs().size(), live_robots_, t, rtf);
  }

  void finish(const std::string& why) {
    finished_ = true;
    const double t = now();
    commander_->finish(t);
    std::size_t done = 0;
    for (const auto& j : commander_->search_jobs()) done += completed_.count(j.id);
    nlohmann::json s{{"reason", why},
                     {"end_s", t},
                     {"search_jobs", commander_->search_jobs().size()},
                     {"search_jobs_done", done},
                     {"guard_posts", commander_->guard_jobs().size()},
                     {"guard_posts_occupied", occupied_posts()},
                     {"robots_registered", live_robots_},
                     {"robots_lost", robots_lost_},
                     {"dispatchers_lost", dispatchers_lost_},
                     {"robot_status_heard", status_heard_},
                     {"seed", ctx_.master_seed()}};
    s["search_complete_s"] = search_done_s_ ? nlohmann::json(*search_done_s_) : nlohmann::json();
    s["protect_complete_s"] = posts_full_s_ ? nlohmann::json(*posts_full_s_) : nlohmann::json();
    for (const auto& e : record_.events())
      if (e.kind == twin::EventKind::kOoiFound) {
        s["ooi_found_s"] = e.time_s;
        s["ooi_found_by"] = e.robot ? nlohmann::json(*e.robot) : nlohmann::json();
        break;
      }
    std::uint64_t dup = 0;
    for (const auto& [id, team] : teams_)
      if (team.report) dup += team.report->duplicate_completions;
    s["duplicate_completions"] = dup;
    ctx_.log().info("mission over ({}): {}", why, s.dump());
    // The events are already in events.csv / events.jsonl (streamed); the summary says the
    // mission is over, so it comes last and appears whole or not at all.
    if (auto e = files_.write_json("summary.json", s)) ctx_.log().error("{}", *e);
  }

  ProcessContext& ctx_;
  const twin::MissionConfig& mission_;
  BaseRadios& radios_;
  ServiceRegistry& registry_;
  std::shared_ptr<const dispatch::TravelCost> cost_;
  ServicePlacements placements_;
  twin::MissionRecord& record_;
  RecordFiles files_;
  std::unique_ptr<twin::Commander> commander_;
  std::map<dispatch::TeamId, TeamState> teams_;
  std::set<dispatch::JobId> completed_;
  std::set<int> known_robots_;
  std::size_t live_robots_ = 0;
  std::uint64_t status_heard_ = 0;
  std::size_t robots_lost_ = 0;
  std::size_t dispatchers_lost_ = 0;
  bool search_started_ = false;
  bool finished_ = false;
  std::optional<double> start_wait_from_s_;
  std::optional<double> search_done_s_;
  std::optional<double> posts_full_s_;
  double next_progress_wall_s_ = 0.0;
  double last_progress_wall_s_ = 0.0;
  double last_progress_sim_s_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  twin::MissionConfig mission;
  BaseServiceSpec spec;
  spec.kind = "commander";
  spec.description = "Mission stages, splitting jobs among dispatchers: the command center.";
  spec.radio_location = RadioLocation::kCommandCenter;
  spec.radio_id = [](int) { return radio::kCommanderAddress; };
  spec.read_config = [&](const YAML::Node& root, ConfigErrors& errors) { mission = twin::read_mission_config(root, errors); };
  spec.run = [&](ProcessContext& ctx, int, ServiceRegistry& registry) {
    BaseRadios radios(ctx, radio::kCommanderAddress, /*with_radio=*/true);
    // The record streams from the start (issue 7: a killed run keeps what it recorded).
    twin::MissionRecord record;
    const RecordFiles files(mission.record_dir);
    if (mission.record_dir)
      if (auto st = record.stream_to(*mission.record_dir); !st) ctx.log().error("run record: {}", st.error());
    if (mission.mapping) {
      record.add({ctx.clock().now_s(), twin::EventKind::kStageChange, {}, {}, {}, "mapping"});
      MappingStage stage(ctx, radios);
      const bool map_final = stage.wait_until_final(mission.max_sim_s);
      nlohmann::json m{{"end_s", ctx.clock().now_s()}, {"final", map_final}};
      if (const auto& st = stage.last())
        m["status"] = {{"known_fraction", st->known_fraction}, {"scans_fused", st->scans_fused},
                       {"mappers_heard", st->mappers_heard}, {"mappers_done", st->mappers_done},
                       {"mapping_s", st->mapping_s}, {"version", st->version}, {"end_reason", st->end_reason}};
      if (auto e = files.write_json("mapping.json", m)) ctx.log().error("{}", *e);
      if (!map_final) {
        if (ctx.stop_requested()) return 0;
        // The mission ends here: say so where a run script waits for it.
        nlohmann::json s{{"reason", "max_sim_s reached while mapping"}, {"end_s", ctx.clock().now_s()},
                         {"seed", ctx.master_seed()}};
        if (auto e = files.write_json("summary.json", s)) ctx.log().error("{}", *e);
        return 1;
      }
    }
    auto map = twin::fetch_mission_map(radios.wired(), [&] { radios.pump(); }, ctx.stop_flag(), mission);
    if (!map) {
      if (ctx.stop_requested()) return 0;
      ctx.log().error("{}", map.error());
      return 1;
    }
    if (auto e = files.write_mission_map(*map)) ctx.log().error("run record: {}", *e);
    const auto cc = map->command_center_m;
    ctx.log().info("command center at ({:.2f}, {:.2f}); {} team dispatchers", cc.x_m, cc.y_m, mission.dispatchers);
    CommandCenter center(ctx, mission, radios, registry, std::make_shared<twin::TgTravelCost>(*map->tg), cc,
                         record);
    return center.run();
  };
  return run_base_service(argc, argv, spec);
}
