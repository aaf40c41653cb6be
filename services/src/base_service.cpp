#include "centibots/services/base_service.hpp"

#include "centibots/services/process.hpp"

namespace centibots {

int run_base_service(int argc, char** argv, const BaseServiceSpec& spec) {
  int instance = 0;
  ProcessDefinition def;
  def.kind = spec.kind;
  def.description = spec.description;
  def.add_flags = [&](CLI::App& app) {
    app.add_option(spec.id_flag, instance, spec.id_is_team ? "Team id" : "Instance id")->check(CLI::Range(0, 1000));
  };
  def.run = [&](ProcessContext& ctx) {
    ServiceInfo info;
    info.id = instance;
    info.name = spec.kind + "-" + std::to_string(instance);
    info.team = spec.id_is_team ? instance : -1;
    info.capabilities = spec.capabilities;
    info.radio_location = spec.radio_location;
    info.radio_id = spec.radio_id ? spec.radio_id(instance) : -1;
    ctx.announce(info);
    ctx.watch_registry(log_registry_changes(ctx.logger()));
    ctx.log().info("{} up", info.name);
    ctx.wait_for_stop();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}

}  // namespace centibots
