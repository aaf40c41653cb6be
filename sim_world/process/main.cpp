// sim_world: the ground truth — building, robot bodies (motion, collisions, batteries),
// sensors, the radio medium and the sim clock — served to the robot processes over DDS.
#include <unistd.h>

#include "centibots/common/map_io.hpp"
#include "centibots/services/process.hpp"
#include "sim_loop.hpp"
#include "sim_world_config.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  SimWorldConfig config;
  ProcessDefinition def;
  def.kind = "sim_world";
  def.description = "The ground truth: building, robot bodies, sensors, radio medium, sim clock.";
  def.read_config = [&](const YAML::Node& root, ConfigErrors& errors) { config = read_sim_world_config(root, errors); };
  def.run = [&](ProcessContext& ctx) {
    const std::string map_file = config.map.value_or(std::string(CENTIBOTS_CONFIG_DIR) + "/buildings/office.yaml");
    auto grid = load_map_server(map_file);
    if (!grid) {
      ctx.log().error("cannot load the building: {}", grid.error().to_string());
      return 2;
    }
    auto world = world::World::create({std::move(grid).value(), config.world, ctx.master_seed()});
    if (!world) {
      ctx.log().error("cannot create the world from {}: {}", map_file, world.error().message);
      return 2;
    }
    ctx.log().info("world from {}: command center at ({:.2f}, {:.2f}), congestion {}, {}", map_file,
                   (*world)->command_center_m().x(), (*world)->command_center_m().y(),
                   config.world.congestion ? "on" : "off",
                   config.as_fast_as_possible ? std::string("as fast as possible")
                                              : fmt::format("real-time factor {}", config.real_time_factor));
    SimLoop loop(ctx, config, std::move(world).value());
    ServiceInfo info;
    info.id = 0;
    info.name = "sim_world-0";
    info.capabilities = {"clock", "radio-medium", "bodies"};
    ctx.announce(info);
    auto log_changes = log_registry_changes(ctx.logger());
    char host[256] = {0};
    ::gethostname(host, sizeof(host) - 1);
    const std::string this_host = host;
    ctx.watch_registry([&](const RegistryChange& c) {
      log_changes(c);
      if (c.info.kind != "robot_agent") return;
      if (c.kind == RegistryChange::Kind::kJoined) {
        loop.on_robot_joined(c.info.id);
      } else if (c.kind == RegistryChange::Kind::kLeft) {
        // Only a lease can expire on a live process (200 processes on 2 cores starve some);
        // a shutdown or a lost participant means it is gone.
        const bool maybe_alive = c.reason == "lease expired" && c.info.host == this_host && c.info.pid > 0;
        loop.on_robot_gone(c.info.id, maybe_alive ? std::optional<int>(c.info.pid) : std::nullopt);
      }
    });
    loop.run();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
