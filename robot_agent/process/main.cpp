// robot_agent --id N --role mapper|explorer|link: one robot's brain as its own process.
// It announces itself, gets its body from sim_world (body I/O) and its radio (relayed by
// sim_world, or direct on a real network), then runs its behaviour: the mission brain
// (brain_runner.hpp), a scripted path with radio probes (robot_agent.script), or nothing.
#include <atomic>

#include "centibots/common/radio_ping.hpp"
#include "brain_runner.hpp"
#include "linked_body.hpp"
#include "mapper_runner.hpp"
#include "centibots/services/direct_radio.hpp"
#include "centibots/services/process.hpp"
#include "centibots/services/sim_radio.hpp"
#include "robot_agent_config.hpp"

using namespace centibots;

namespace {

void run_script(ProcessContext& ctx, int id, const RobotScript& script, BodyLink& body, radio::Radio& radio) {
  // Wait for the body's first state: the start pose.
  std::optional<BodyStateSample> start;
  while (!ctx.stop_requested() && !(start = body.latest_state())) ctx.clock().sleep_for(0.2, ctx.stop_flag());
  if (!start) return;
  std::vector<std::pair<double, double>> path;
  for (const auto& [dx, dy] : script.waypoints_m) path.emplace_back(start->x_m + dx, start->y_m + dy);
  std::uint32_t path_command = 0;
  if (!path.empty()) path_command = body.follow(path);
  std::uint32_t sequence = 0;
  PeriodicTimer ping_timer(ctx.clock(), script.ping_period_s);
  while (ping_timer.wait(ctx.stop_flag())) {
    const auto s = body.latest_state();
    if (s && !s->alive) {
      ctx.log().info("body dead (battery {:.2f}): stopping the script", s->battery_level);
      ctx.wait_for_stop();
      return;
    }
    if (script.loop && !path.empty() && s && s->waypoints_done && s->last_command_sequence >= path_command) {
      path_command = body.follow(path);
    }
    ++sequence;
    for (int target : script.ping_targets) {
      const auto result = radio.send(target, radio::Ping{id, sequence, ctx.clock().now_s()});
      ctx.log().debug("ping {} to {}: {}", sequence, target, radio::to_string(result));
    }
  }
}

}  // namespace

/// How often (wall s) a robot still without a body says so at info level.
constexpr double kBodyWaitReportPeriodS = 10.0;

int main(int argc, char** argv) {
  int id = -1;
  std::string role = "explorer";
  RobotAgentConfig config;
  BrainSetup brain_setup;
  ProcessDefinition def;
  def.kind = "robot_agent";
  def.description = "One robot's brain: behaviours, path planner, radio.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("--id", id, "Robot id (also its radio address)")->required()->check(CLI::Range(0, 99999));
    app.add_option("--role", role, "Agent role")->check(CLI::IsMember({"mapper", "explorer", "link"}));
  };
  def.flags_to_config = [&](YAML::Node& root) { root["_process_name"] = "robot-" + std::to_string(id); };
  def.read_config = [&](const YAML::Node& root, ConfigErrors& errors) {
    config = read_robot_agent_config(root, errors);
    brain_setup = read_brain_setup(root, errors);
  };
  def.run = [&](ProcessContext& ctx) {
    ServiceInfo info;
    info.id = id;
    info.name = "robot-" + std::to_string(id);
    info.capabilities = {"role:" + role, role == "mapper" ? "laser" : "camera"};
    info.radio_location = RadioLocation::kRobot;
    info.radio_id = id;
    ServiceAnnouncer& announcer = ctx.announce(info);

    std::unique_ptr<radio::Transport> transport;
    if (config.radio == RadioTransportKind::kSim) transport = std::make_unique<SimRadioTransport>(ctx.participant(), id);
    else transport = std::make_unique<DirectRadioTransport>(ctx.participant(), id);
    std::unique_ptr<LinkedBody> body;
    const std::string type = config.robot_type.value_or(role == "mapper" ? "pioneer2" : "amigobot");
    if (config.body) {
      body = std::make_unique<LinkedBody>(ctx.participant(), id, role == "mapper");
      WallClock wall;
      const double started_s = wall.now_s();
      double next_report_s = started_s + kBodyWaitReportPeriodS;
      while (!ctx.stop_requested() && !body->latest()) {
        body->link().hello(type);
        ctx.log().debug("hello to sim_world ({} matched)", body->link().matched_sim_worlds());
        wall.sleep_for(config.hello_period_s, ctx.stop_flag());
        if (wall.now_s() >= next_report_s) {  // a robot stuck here says so, with what it sees
          ctx.log().info("still waiting for a body from sim_world after {:.0f} s ({} sim_world matched)",
                         wall.now_s() - started_s, body->link().matched_sim_worlds());
          next_report_s += kBodyWaitReportPeriodS;
        }
      }
      if (const auto s = body->latest()) {
        ctx.log().info("robot {} up as {}: body {} at ({:.2f}, {:.2f})", id, role, type, s->x_m, s->y_m);
      }
    } else {
      ctx.log().info("robot {} up as {} (no body)", id, role);
    }
    if (!config.script && config.behaviour == RobotBehaviour::kMission && body && !ctx.stop_requested()) {
      std::unique_ptr<GridFollower> fused_map;
      if (brain_setup.mission.mapping) {
        fused_map = std::make_unique<GridFollower>(ctx.participant());
        if (!fused_map->ok()) {
          ctx.log().error("no reader for the fused map's topic: cannot plan in a mission that maps first");
          return 2;
        }
      }
      if (role != "mapper") return run_brain(ctx, brain_setup, id, type, *body, *transport, std::nullopt, fused_map.get());
      const MapperExit mapped = run_mapper(ctx, brain_setup.mission, id, *body, *transport);
      if (!mapped.explore_next || ctx.stop_requested()) return mapped.status;
      // Mapping is over: the same robot searches (paper: agent roles change with the stage),
      // so a 100-robot mission searches with all 100; the registry says so from now on.
      announcer.update([](ServiceInfo& i) { i.capabilities = {"role:explorer", "laser", "camera"}; });
      ctx.log().info("robot {} switches from mapper to explorer", id);
      return run_brain(ctx, brain_setup, id, type, *body, *transport, mapped.home_m, fused_map.get());
    }
    // Idle or scripted: the radio answers nothing but logs the probes it hears.
    auto logger = ctx.logger();
    radio::Radio radio(*transport, ctx.services_config().radio, [&ctx] { return ctx.clock().now_s(); },
                       [logger](const std::string& s) { logger->warn("{}", s); });
    radio.on<radio::Ping>([&ctx](const radio::Envelope& e, const radio::Ping& p) {
      ctx.log().info("ping {} from {} received (sent {:.2f}, now {:.2f})", p.sequence, e.source, p.sent_s,
                     ctx.clock().now_s());
    });
    if (config.script && body) run_script(ctx, id, *config.script, body->link(), radio);
    ctx.wait_for_stop();
    const auto st = radio.stats();
    ctx.log().info("radio: sent {} received {} refused {} dropped {}", st.sent, st.received,
                   st.refused_oversize + st.refused_rate + st.refused_transport,
                   st.dropped_malformed + st.dropped_unknown_kind + st.dropped_oversize);
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
