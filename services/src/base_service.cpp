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
  def.read_config = spec.read_config;
  def.run = [&](ProcessContext& ctx) {
    ServiceInfo info;
    info.id = instance;
    info.name = spec.kind + "-" + std::to_string(instance);
    info.team = spec.id_is_team ? instance : -1;
    info.capabilities = spec.capabilities;
    info.radio_location = spec.radio_location;
    info.radio_id = spec.radio_id ? spec.radio_id(instance) : -1;
    ctx.announce(info);
    auto log_change = log_registry_changes(ctx.logger());
    auto& registry = ctx.watch_registry([log_change, &spec](const RegistryChange& c) {
      log_change(c);
      if (spec.on_registry_change) spec.on_registry_change(c);
    });
    ctx.log().info("{} up", info.name);
    if (spec.run) return spec.run(ctx, instance, registry);
    ctx.wait_for_stop();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}

}  // namespace centibots
