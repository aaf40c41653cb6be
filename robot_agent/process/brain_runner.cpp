#include "brain_runner.hpp"

#include "centibots/common/inflation.hpp"
#include "centibots/common/map_io.hpp"
#include "centibots/common/radio_queue.hpp"
#include "centibots/dispatch/dispatcher_config.hpp"
#include "centibots/dispatch/hierarchy.hpp"
#include "centibots/robot/brain.hpp"
#include "centibots/robot/planning_inflation.hpp"
#include "centibots/spare/planner.hpp"
#include "centibots/twin/mission_config.hpp"
#include "centibots/twin/tg_travel_cost.hpp"

namespace centibots {
namespace {

/// Brain step period, sim seconds: acts poll the body this often.
constexpr double kStepPeriodS = 0.2;
/// While mapping goes on, a newer fused map replaces the planner's at most this often (sim
/// seconds): the robots only wait then, and a hundred of them re-inflating every published
/// map would cost a core. The final map replaces it at once.
constexpr double kGrowingMapPeriodS = 30.0;

}  // namespace

BrainSetup read_brain_setup(const YAML::Node& root, ConfigErrors& errors) {
  BrainSetup s;
  s.mission = twin::read_mission_config(root, errors);
  s.dispatcher = dispatch::read_dispatcher_config(root["dispatcher"], "dispatcher", errors);
  s.chooser = dispatch::read_chooser_config(root["chooser"], "chooser", errors);
  // sim_world reads and reports its own section; only the types are needed here.
  const YAML::Node sim_world = root["sim_world"];
  s.robot_types = world::read_robot_types(sim_world && sim_world.IsMap() ? sim_world["robot_types"] : YAML::Node(),
                                          "sim_world.robot_types", errors);
  return s;
}

int run_brain(ProcessContext& ctx, const BrainSetup& setup_in, int robot_id, const std::string& body_type,
              LinkedBody& body, radio::Transport& transport, std::optional<Eigen::Vector2d> home_m,
              GridFollower* fused_map) {
  const BrainSetup* setup = &setup_in;
  const auto type = setup->robot_types.find(body_type);
  if (type == setup->robot_types.end()) {
    ctx.log().error("body type '{}' is not among sim_world.robot_types", body_type);
    return 2;
  }
  const double inflation_m = robot::planning_inflation_m(type->second.radius_m);
  const std::string map_file = twin::mission_map_file(setup->mission);
  auto grid = load_map_server(map_file);
  if (!grid) {
    ctx.log().error("{}: {}", map_file, grid.error().message);
    return 2;
  }
  // From an unknown building the robot knows nothing yet: it plans on the fused map as
  // map_publisher grows it, never on the building's file (which only gives the extent).
  robot::PathPlanner planner(fused_map != nullptr
                                 ? OccupancyGrid(grid->width(), grid->height(), grid->resolution_m(), grid->origin_m())
                                 : inflate_obstacles(*grid, inflation_m));
  double next_map_s = 0.0;
  bool have_final_map = false;
  const auto follow_map = [&](double now_s) {
    if (fused_map == nullptr || have_final_map) return;
    auto taken = fused_map->take_newer();
    if (!taken) {
      ctx.log().warn("{}: planning on the map it had", taken.error());
      return;
    }
    const auto& u = *taken;
    if (!u) return;
    if (!u->final && now_s < next_map_s) return;
    next_map_s = now_s + kGrowingMapPeriodS;
    planner = robot::PathPlanner(inflate_obstacles(u->grid, inflation_m));
    have_final_map = u->final;
    if (u->final) ctx.log().info("planning on the final fused map (version {})", u->version);
  };
  // Managed robots never rank jobs: straight-line costs are enough for the dispatcher
  // chooser, and a robot process stays small. Bidders rank on the TG like the dispatcher.
  std::unique_ptr<spare::Planner> tg;
  std::shared_ptr<const dispatch::TravelCost> cost = std::make_shared<dispatch::EuclideanTravelCost>();
  if (setup->dispatcher.mode == dispatch::DispatchMode::auction) {
    const auto cc = twin::mission_command_center(setup->mission, *grid);
    if (!cc) {
      ctx.log().error("{}", cc.error());
      return 2;
    }
    auto p = spare::Planner::create(*grid, spare::SpareConfig{}, Eigen::Vector2d(cc->x_m, cc->y_m));
    if (!p) {
      ctx.log().error("{}: cannot build the TG for auction ranking", map_file);
      return 2;
    }
    tg = std::make_unique<spare::Planner>(std::move(*p));
    cost = std::make_shared<twin::TgTravelCost>(*tg);
  }

  radio::QueuedTransport queued(transport);
  auto logger = ctx.logger();
  radio::Radio radio(queued, ctx.services_config().radio, [&ctx] { return ctx.clock().now_s(); },
                     [logger](const std::string& s) { logger->warn("{}", s); });

  const auto start = body.latest();
  robot::BrainConfig bc;
  bc.robot = static_cast<std::uint32_t>(robot_id);
  // Home is where the robot started: the command center's room (paper: all start together).
  if (start) bc.start_m = {start->x_m, start->y_m};
  if (home_m) bc.start_m = *home_m;
  bc.teams.clear();
  for (int t = 0; t < setup->mission.dispatchers; ++t) bc.teams.push_back(static_cast<dispatch::TeamId>(t));
  bc.preferred_team = dispatch::preferred_team(bc.robot, bc.teams);
  bc.mode = setup->dispatcher.mode;
  bc.strategy = setup->dispatcher.strategy;
  bc.chooser = setup->chooser;
  bc.connectivity_wait_s = setup->mission.connectivity_wait_s;
  bc.report_carry_after_s = setup->mission.report_carry_after_s;
  bc.link_regain_after_s = setup->mission.link_regain_after_s;
  bc.link_post_hold_s = setup->mission.link_post_hold_s;
  bc.make_way.clearance_m = setup->mission.make_way_clearance_m;
  robot::RobotBrain brain(bc, planner, cost, body, body, radio);
  brain.set_event_log([&ctx](const std::string& what) { ctx.log().info("{}", what); });
  ctx.log().info("robot {} brain up: {} mode, preferred team {} of {}", robot_id,
                 dispatch::to_string(bc.mode), bc.preferred_team, bc.teams.size());

  std::string last_mode;
  PeriodicTimer timer(ctx.clock(), kStepPeriodS);
  while (timer.wait(ctx.stop_flag())) {
    queued.pump();
    follow_map(ctx.clock().now_s());
    const auto s = body.latest();
    if (s && !s->alive) {
      ctx.log().info("body dead (battery {:.2f}): the brain stops", s->battery_level);
      ctx.wait_for_stop();
      break;
    }
    brain.step(ctx.clock().now_s());
    if (brain.mode_name() != last_mode) {
      last_mode = std::string(brain.mode_name());
      ctx.log().info("mode {} (job {}, jobs done {})", last_mode,
                     brain.job() ? std::to_string(brain.job()->id) : std::string("-"), brain.jobs_done());
    }
  }
  const auto st = radio.stats();
  ctx.log().info("radio: sent {} received {} refused {} dropped {}; jobs done {}", st.sent, st.received,
                 st.refused_oversize + st.refused_rate + st.refused_transport,
                 st.dropped_malformed + st.dropped_unknown_kind + st.dropped_oversize, brain.jobs_done());
  return 0;
}

}  // namespace centibots
