// sim_world: The ground truth: building, robot bodies, sensors, radio medium, sim clock.
// Today it runs the skeleton, announces itself and watches the registry; its real work
// comes with its own issue.
#include "centibots/services/process.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  int instance = 0;
  ProcessDefinition def;
  def.kind = "sim_world";
  def.description = "The ground truth: building, robot bodies, sensors, radio medium, sim clock.";
  def.add_flags = [&](CLI::App& app) { app.add_option("--instance", instance, "Instance id")->check(CLI::Range(0, 1000)); };
  def.run = [&](ProcessContext& ctx) {
    ServiceInfo info;
    info.id = instance;
    info.name = "sim_world-" + std::to_string(instance);
    info.radio_location = RadioLocation::kNone;
    info.radio_id = -1;
    
    ctx.announce(info);
    ctx.watch_registry(log_registry_changes(ctx.logger()));
    ctx.log().info("{} up", info.name);
    ctx.wait_for_stop();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
