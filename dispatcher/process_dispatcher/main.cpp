// dispatcher --team T: One team's job queue: managed and auction modes.
// Today it runs the skeleton, announces itself and watches the registry; its real work
// comes with its own issue.
#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/base_service.hpp"

int main(int argc, char** argv) {
  using namespace centibots;
  BaseServiceSpec spec;
  spec.kind = "dispatcher";
  spec.description = "One team's job queue: managed and auction modes.";
  spec.id_flag = "--team";
  spec.id_is_team = true;
  spec.radio_location = RadioLocation::kCommandCenter;
  spec.radio_id = [](int team) { return radio::kDispatcherBase + team; };
  return run_base_service(argc, argv, spec);
}
