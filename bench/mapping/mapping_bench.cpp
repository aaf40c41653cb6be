// Mapping benchmark (issue 6): explores each map with 1, 2, 4 and 6 mappers and prints, as
// its last line, {"runs": [{"map", "mappers", "mapped_fraction", "wrong_fraction",
// "time_s"}...]}. time_s is sim seconds until no mapper had a reachable frontier (or the
// limit, then "complete": false).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "centibots/common/map_io.hpp"
#include "centibots/mapping/exploration.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Mapping benchmark: mapped fraction, wrong fraction and time vs mappers"};
  std::vector<std::string> maps;
  std::vector<int> counts = {1, 2, 4, 6};
  double time_limit_s = 6000.0;
  std::uint64_t seed = 1;
  app.add_option("--maps", maps, "map_server YAML files")->required();
  app.add_option("--mappers", counts, "mapper counts");
  app.add_option("--time-limit-s", time_limit_s, "sim seconds per run");
  app.add_option("--seed", seed, "master seed");
  bool yield_to_closer = false;
  app.add_flag("--yield-to-closer-claims", yield_to_closer,
               "mappers do not follow a closer teammate to its frontier (MapperParams)");
  centibots::mapping::AssignmentParams assignment;
  app.add_option("--size-weight", assignment.size_weight,
                 "utility per metre of frontier (AssignmentParams::size_weight)");
  app.add_option("--base-utility", assignment.base_utility_m,
                 "utility of any frontier (AssignmentParams::base_utility_m)");
  double squeeze_reach_m = centibots::mapping::MapperParams{}.squeeze_reach_m;
  app.add_option("--squeeze-reach-m", squeeze_reach_m,
                 "a frontier only a squeezing robot gets near is a goal within this path cost "
                 "(MapperParams::squeeze_reach_m)");
  std::string trace_path;
  app.add_option("--trace", trace_path,
                 "JSON lines of every run: each planning view's frontiers and each decision");
  CLI11_PARSE(app, argc, argv);
  std::ofstream trace;
  if (!trace_path.empty()) {
    trace.open(trace_path);
    if (!trace) {
      std::cerr << "error: cannot write " << trace_path << "\n";
      return 2;
    }
  }

  nlohmann::json runs = nlohmann::json::array();
  for (const std::string& path : maps) {
    auto truth = centibots::load_map_server(path);
    if (!truth) {
      std::cerr << "error: " << truth.error().to_string() << "\n";
      return 2;
    }
    const std::string name = std::filesystem::path(path).stem().string();
    for (int m : counts) {
      centibots::mapping::ExplorationParams p;
      p.mapper_count = m;
      p.master_seed = seed;
      p.time_limit_s = time_limit_s;
      p.mapper.yield_to_closer_claims = yield_to_closer;
      p.mapper.assignment = assignment;
      p.mapper.squeeze_reach_m = squeeze_reach_m;
      if (trace.is_open()) {
        trace << nlohmann::json{{"run", name + "/" + std::to_string(m)}}.dump() << "\n";
        p.on_view = [&](double t, const centibots::mapping::PlanningView& v) {
          nlohmann::json fs = nlohmann::json::array();
          for (const auto& f : v.frontiers) fs.push_back({f.goal_m.x(), f.goal_m.y(), f.size});
          trace << nlohmann::json{{"t", t}, {"view", fs}}.dump() << "\n";
        };
        p.on_decision = [&](double t, std::size_t i, const centibots::mapping::MapperPose& at,
                            const centibots::mapping::MapperDecision& d) {
          trace << nlohmann::json{{"t", t},
                                  {"m", i},
                                  {"x", at.x_m},
                                  {"y", at.y_m},
                                  {"s", static_cast<int>(d.status)},
                                  {"g", {d.goal_m.x(), d.goal_m.y()}},
                                  {"c", d.claim ? d.claim->cost_m : 0.0}}
                       .dump()
                << "\n";
        };
      }
      const auto wall0 = std::chrono::steady_clock::now();
      auto r = centibots::mapping::run_exploration(*truth, p);
      if (!r) {
        std::cerr << "error: " << name << " with " << m << " mappers: " << r.error() << "\n";
        return 1;
      }
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      nlohmann::json run = {{"map", name},
                            {"mappers", m},
                            {"mapped_fraction", r->quality.mapped_fraction},
                            {"wrong_fraction", r->quality.wrong_fraction},
                            {"time_s", r->time_s},
                            {"complete", r->complete},
                            {"wall_s", wall_s}};
      std::cout << run.dump() << std::endl;
      runs.push_back(run);
    }
  }
  std::cout << nlohmann::json{{"runs", runs}}.dump() << std::endl;
  return 0;
}
