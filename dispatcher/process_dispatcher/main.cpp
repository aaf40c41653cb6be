// dispatcher --team T: one team's job queue (paper section 4) as a process. Jobs come from
// the commander over the wired network (TeamJobList, the team's whole list, idempotent);
// robots talk to it over the radio through the base station; every second of sim time it
// reports the jobs it knows and the completions it has heard of to the commander, which is
// how a dispatcher's death loses nothing the commander cannot hand to another team. With a
// mission record_dir it streams its own part of the run record (assignments, re-queues,
// replacements: twin::DispatchEventRecorder) to <record_dir>/dispatcher-<team>/.
#include <set>

#include "centibots/common/radio_addresses.hpp"
#include "centibots/dispatch/dispatcher.hpp"
#include "centibots/robot/messages.hpp"
#include "centibots/services/base_radios.hpp"
#include "centibots/services/base_service.hpp"
#include "centibots/spare/planner.hpp"
#include "centibots/twin/dispatch_events.hpp"
#include "centibots/twin/map_fetch.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/tg_travel_cost.hpp"
#include "centibots/twin/world_link_model.hpp"
#include "centibots/world/world_config.hpp"

namespace {
using namespace centibots;
/// Dispatcher tick (auction timeouts, re-queues, guard replacement), sim seconds.
constexpr double kTickS = 0.2;
constexpr double kReportS = 1.0;
}  // namespace

int main(int argc, char** argv) {
  twin::MissionConfig mission;
  dispatch::DispatcherConfig config;
  world::RadioConfig radio;  // sim_world's, for the link chains' radio model
  BaseServiceSpec spec;
  spec.kind = "dispatcher";
  spec.description = "One team's job queue: managed and auction modes, the strategies.";
  spec.id_flag = "--team";
  spec.id_is_team = true;
  spec.radio_location = RadioLocation::kCommandCenter;
  spec.radio_id = [](int team) { return radio::kDispatcherBase + team; };
  spec.read_config = [&](const YAML::Node& root, ConfigErrors& errors) {
    mission = twin::read_mission_config(root, errors);
    config = dispatch::read_dispatcher_config(root["dispatcher"], "dispatcher", errors);
    dispatch::validate(config, "dispatcher", errors);
    // A missing key gives an invalid node, which throws on any question but its truth.
    const YAML::Node sw = root["sim_world"];
    const YAML::Node w = sw && sw.IsMap() ? sw["world"] : YAML::Node();
    if (w && w.IsMap() && w["radio"]) {
      ConfigReader r(w["radio"], "sim_world.world.radio", errors);
      world::read_radio_config(r, radio);
      world::validate_radio_config(radio, "sim_world.world.radio", errors);
    }
  };
  spec.run = [&](ProcessContext& ctx, int team, ServiceRegistry&) {
    const int address = radio::kDispatcherBase + team;
    BaseRadios radios(ctx, address, /*with_radio=*/true);
    auto map = twin::fetch_mission_map(radios.wired(), [&] { radios.pump(); }, ctx.stop_flag(), mission);
    if (!map) {
      if (ctx.stop_requested()) return 0;
      ctx.log().error("{}", map.error());
      return 1;
    }
    const auto& tg = map->tg;
    auto cost = std::make_shared<twin::TgTravelCost>(*tg);
    config.team = static_cast<dispatch::TeamId>(team);
    config.start_m = map->command_center_m;
    config.protect.enabled = mission.protect;
    const world::WallMap walls(map->grid);  // before the dispatcher: its link model reads it
    dispatch::Dispatcher dispatcher(config, cost);
    dispatcher.set_link_model(std::make_shared<twin::WorldLinkModel>(walls, radio));
    ctx.log().info("team {} dispatcher: {} mode, {} strategy, TG of {} vertices", team,
                   dispatch::to_string(config.mode), dispatch::to_string(config.strategy),
                   tg->graph().vertices().size());

    twin::MissionRecord record;
    twin::DispatchEventRecorder record_events;
    if (mission.record_dir) {
      const std::string dir = *mission.record_dir + "/dispatcher-" + std::to_string(team);
      if (auto st = record.stream_to(dir); !st) ctx.log().error("run record: {}", st.error());
    }
    std::set<dispatch::JobId> heard_done;  // completions of any team's jobs reported to us
    auto emit = [&](const std::vector<dispatch::Outgoing>& outs) {
      if (record.streaming()) record_events.record(record, ctx.clock().now_s(), config.team, outs);
      for (const auto& o : outs) robot::send_outgoing(radios.radio(), o);
    };
    robot::on_incoming(radios.radio(), [&](const radio::Envelope&, const dispatch::Incoming& in) {
      if (const auto* d = std::get_if<dispatch::JobDone>(&in)) heard_done.insert(d->job);
      emit(dispatcher.handle(in, ctx.clock().now_s()));
    });
    radios.wired().on<twin::TeamJobList>([&](const radio::Envelope&, const twin::TeamJobList& m) {
      if (m.team != static_cast<dispatch::TeamId>(team)) return;
      if (m.robots) dispatcher.expect_robots(*m.robots);
      const auto added = dispatcher.add_jobs(m.jobs);
      if (added > 0) ctx.log().info("{} new jobs from the commander ({} known)", added, dispatcher.jobs().size());
    });

    double next_report_s = 0.0;
    PeriodicTimer timer(ctx.clock(), kTickS);
    while (timer.wait(ctx.stop_flag())) {
      radios.pump();
      const double now = ctx.clock().now_s();
      emit(dispatcher.tick(now));
      if (now < next_report_s) continue;
      next_report_s = now + kReportS;
      twin::DispatcherReport r;
      r.team = static_cast<dispatch::TeamId>(team);
      r.jobs_known = static_cast<std::uint32_t>(dispatcher.jobs().size());
      std::set<dispatch::JobId> done = heard_done;
      for (const auto& c : dispatcher.jobs().completions()) done.insert(c.job);
      r.completed.assign(done.begin(), done.end());
      r.open = static_cast<std::uint32_t>(dispatcher.jobs().count(dispatch::JobState::open));
      r.assigned = static_cast<std::uint32_t>(dispatcher.jobs().count(dispatch::JobState::assigned));
      r.robots = static_cast<std::uint32_t>(dispatcher.robots().active_count(now, 10.0));
      r.guard_posts_occupied = static_cast<std::uint32_t>(dispatcher.guards().occupied_posts());
      r.duplicate_completions = dispatcher.stats().duplicate_completions;
      radios.wired().send(radio::kCommanderAddress, r);
    }
    return 0;
  };
  return run_base_service(argc, argv, spec);
}
