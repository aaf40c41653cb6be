// commander: Mission stages, job split among dispatchers, the command center.
// Today it runs the skeleton, announces itself and watches the registry; its real work
// comes with its own issue.
#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/base_service.hpp"

int main(int argc, char** argv) {
  using namespace centibots;
  BaseServiceSpec spec;
  spec.kind = "commander";
  spec.description = "Mission stages, job split among dispatchers, the command center.";
  spec.radio_location = RadioLocation::kCommandCenter;
  spec.radio_id = [](int) { return radio::kCommanderAddress; };
  return run_base_service(argc, argv, spec);
}
