// centibots_map_quality: a map (map_publisher's saved map.yaml, say) against the building's
// ground truth — the fraction of reachable free space mapped and the fraction of known cells
// classified wrongly (issue 6), as one JSON line. Reachable: from the command center (the
// truth's most open point), as the mission and the mapping benchmark measure it.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

#include "centibots/common/map_io.hpp"
#include "centibots/mapping/map_quality.hpp"
#include "centibots/world/command_center.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Quality of a map against the ground truth: mapped and wrong fractions"};
  std::string map_path, truth_path;
  app.add_option("--map", map_path, "map_server YAML of the map to judge")->required();
  app.add_option("--truth", truth_path, "map_server YAML of the building's truth")->required();
  CLI11_PARSE(app, argc, argv);
  const auto map = centibots::load_map_server(map_path);
  if (!map) {
    std::cerr << "error: " << map.error().to_string() << "\n";
    return 2;
  }
  const auto truth = centibots::load_map_server(truth_path);
  if (!truth) {
    std::cerr << "error: " << truth.error().to_string() << "\n";
    return 2;
  }
  const auto cc = centibots::world::most_open_point(*truth);
  if (!cc) {
    std::cerr << "error: " << truth_path << ": no free cell to measure reachability from\n";
    return 2;
  }
  const auto q = centibots::mapping::evaluate_map(*map, *truth, *cc);
  if (!q) {
    std::cerr << "error: " << q.error() << "\n";
    return 1;
  }
  std::cout << nlohmann::json{{"mapped_fraction", q->mapped_fraction},
                              {"wrong_fraction", q->wrong_fraction},
                              {"reachable_free_cells", q->reachable_free_cells},
                              {"mapped_free_cells", q->mapped_free_cells},
                              {"known_cells", q->known_cells},
                              {"wrong_cells", q->wrong_cells}}
                   .dump()
            << "\n";
  return 0;
}
