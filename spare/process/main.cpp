// spare: Task inference: grid to topological graph to placements.
// Today it runs the skeleton, announces itself and watches the registry; its real work
// comes with its own issue.
#include "centibots/services/base_service.hpp"

int main(int argc, char** argv) {
  using namespace centibots;
  BaseServiceSpec spec;
  spec.kind = "spare";
  spec.description = "Task inference: grid to topological graph to placements.";
  return run_base_service(argc, argv, spec);
}
