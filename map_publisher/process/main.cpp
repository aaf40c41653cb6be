// map_publisher: Fuses mapper scans into the occupancy grid and publishes it.
// Today it runs the skeleton, announces itself and watches the registry; its real work
// comes with its own issue.
#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/process.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  int instance = 0;
  ProcessDefinition def;
  def.kind = "map_publisher";
  def.description = "Fuses mapper scans into the occupancy grid and publishes it.";
  def.add_flags = [&](CLI::App& app) { app.add_option("--instance", instance, "Instance id")->check(CLI::Range(0, 1000)); };
  def.run = [&](ProcessContext& ctx) {
    ServiceInfo info;
    info.id = instance;
    info.name = "map_publisher-" + std::to_string(instance);
    info.radio_location = RadioLocation::kCommandCenter;
    info.radio_id = radio::kMapPublisherAddress;
    
    ctx.announce(info);
    ctx.watch_registry(log_registry_changes(ctx.logger()));
    ctx.log().info("{} up", info.name);
    ctx.wait_for_stop();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
