#pragma once
// The skeleton of a base-station service (commander, dispatcher, map_publisher, spare): the
// process skeleton, its instance flag, the announcement, a registry view that logs joins
// and leaves (the discovery benchmark reads them), then the service's own work.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "centibots/common/config.hpp"
#include "centibots/services/process.hpp"
#include "centibots/services/service_info.hpp"

namespace centibots {

struct BaseServiceSpec {
  std::string kind;
  std::string description;
  /// The flag that sets the instance id ("--instance", or "--team" for dispatchers).
  std::string id_flag = "--instance";
  /// The instance id is also the service's team (dispatchers).
  bool id_is_team = false;
  RadioLocation radio_location = RadioLocation::kNone;
  /// Radio address from the instance id; unset: no radio (-1).
  std::function<int(int instance)> radio_id;
  std::vector<std::string> capabilities;
  /// Reads and validates the service's own config sections (errors: exit 2 at start).
  std::function<void(const YAML::Node& root, ConfigErrors& errors)> read_config;
  /// The service's work, until stop; the registry view is live. Unset: wait for stop.
  std::function<int(ProcessContext& ctx, int instance, ServiceRegistry& registry)> run;
  /// Registry changes, after they are logged (called on a DDS thread).
  std::function<void(const RegistryChange&)> on_registry_change;
};

int run_base_service(int argc, char** argv, const BaseServiceSpec& spec);

}  // namespace centibots
