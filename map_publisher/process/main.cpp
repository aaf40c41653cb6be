// map_publisher: Fuses mapper scans into the occupancy grid and publishes it.
// Today it runs the skeleton, announces itself and watches the registry; its real work
// comes with its own issue.
#include "centibots/common/radio_addresses.hpp"
#include "centibots/services/base_service.hpp"

int main(int argc, char** argv) {
  using namespace centibots;
  BaseServiceSpec spec;
  spec.kind = "map_publisher";
  spec.description = "Fuses mapper scans into the occupancy grid and publishes it.";
  spec.radio_location = RadioLocation::kCommandCenter;
  spec.radio_id = [](int) { return radio::kMapPublisherAddress; };
  return run_base_service(argc, argv, spec);
}
