#pragma once
// A base-station service that, for now, only runs the skeleton, announces itself and keeps
// a registry view (logging joins and leaves). commander, dispatcher, map_publisher and spare
// start from it until their libraries are wired to DDS.
#include <functional>
#include <string>
#include <vector>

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
};

int run_base_service(int argc, char** argv, const BaseServiceSpec& spec);

}  // namespace centibots
