// SPARE benchmark (issue 3, item 2): per map, TG build time, annealing times, costs against
// random and best-of-20, and camera coverage. A row per map, then one JSON line.
//   bench_spare [--config FILE] MAP.yaml...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "centibots/common/map_io.hpp"
#include "centibots/spare/coverage.hpp"
#include "centibots/spare/planner.hpp"

using namespace centibots;
using namespace centibots::spare;

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Robots at the paper's density: 100+ robots for ~2,200 m², i.e. one per 22 m² of floor.
int robots_for(const OccupancyGrid& g) {
  std::size_t free = 0;
  for (const auto v : g.data()) free += (v >= 0 && v < 50) ? 1 : 0;
  const double area = static_cast<double>(free) * g.resolution_m() * g.resolution_m();
  return std::max(5, static_cast<int>(std::lround(area / 22.0)));
}

}  // namespace

int main(int argc, char** argv) {
  SpareConfig cfg;
  std::vector<std::string> maps;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) {
      auto c = load_spare_config(argv[++i]);
      if (!c) {
        std::fprintf(stderr, "bench_spare: %s\n", c.error().c_str());
        return 2;
      }
      cfg = *c;
    } else {
      maps.push_back(a);
    }
  }
  nlohmann::json out;
  out["maps"] = nlohmann::json::array();
  std::printf("%-16s %9s %5s %6s %7s %8s %8s %9s %9s %9s %9s %8s %6s\n", "map", "cells", "nodes", "robots",
              "tg_ms", "sa_s_ms", "sa_p_ms", "search", "s_random", "s_best20", "protect", "p_random", "cover");
  for (const std::string& path : maps) {
    auto grid = load_map_server(path);
    if (!grid) {
      std::fprintf(stderr, "bench_spare: %s\n", grid.error().to_string().c_str());
      return 2;
    }
    const std::string name = std::filesystem::path(path).stem().string();
    auto planner = Planner::create(*grid, cfg);
    if (!planner) {
      std::fprintf(stderr, "bench_spare: %s: %s\n", name.c_str(), planner.error().message.c_str());
      return 2;
    }
    const TopoGraph& tg = planner->graph();
    // Command centre near the map's lower-left corner; the OOI as far from it as the TG goes.
    const int cc = *planner->nearest_vertex(grid->origin_m());
    int ooi = cc;
    for (int v = 0; v < tg.vertex_count(); ++v) {
      if (planner->distance_m(cc, v) > planner->distance_m(cc, ooi)) ooi = v;
    }
    PlaceRequest rq;
    rq.robots = robots_for(*grid);
    rq.ooi_m = tg.vertex(ooi).position_m;
    rq.command_center_m = tg.vertex(cc).position_m;
    nlohmann::json row;
    row["name"] = name;
    row["cells"] = grid->cell_count();
    row["tg_nodes"] = tg.vertex_count();
    row["tg_ms"] = planner->build_ms();
    row["robots"] = rq.robots;
    for (const std::string mission : {"search", "protect"}) {
      rq.mission = mission;
      auto model = planner->model_for(rq);
      if (!model) {
        std::fprintf(stderr, "bench_spare: %s\n", model.error().message.c_str());
        return 2;
      }
      std::vector<double> times;
      AnnealResult first;
      for (int s = 1; s <= 7; ++s) {
        const auto t0 = std::chrono::steady_clock::now();
        auto r = anneal(**model, cfg.annealing, static_cast<std::uint64_t>(s));
        times.push_back(ms_since(t0));
        if (s == 1) first = *r;
      }
      row["sa_" + mission + "_ms"] = median(times);
      row[mission + "_cost"] = first.cost;
      row[mission + "_random_cost"] = random_baseline(**model, 1).cost;
      row[mission + "_greedy_cost"] = greedy_baseline(**model).cost;
      if (mission == "search") {
        AnnealOptions longer = cfg.annealing;
        longer.cooling_steps *= 20;
        double best = first.cost;
        for (int s = 101; s <= 120; ++s) best = std::min(best, anneal(**model, longer, static_cast<std::uint64_t>(s))->cost);
        row["best_of_20_search_cost"] = best;
        std::vector<Eigen::Vector2d> views;
        for (const int v : first.placements) views.push_back(tg.vertex(v).position_m);
        row["coverage"] = camera_coverage(*grid, views, cfg.costs.sensor_range_m, tg.vertex(cc).position_m).fraction();
      }
    }
    std::printf("%-16s %9zu %5d %6d %7.1f %8.2f %8.2f %9.0f %9.0f %9.0f %9.0f %8.0f %6.3f\n", name.c_str(),
                grid->cell_count(), tg.vertex_count(), rq.robots, row["tg_ms"].get<double>(),
                row["sa_search_ms"].get<double>(), row["sa_protect_ms"].get<double>(), row["search_cost"].get<double>(),
                row["search_random_cost"].get<double>(), row["best_of_20_search_cost"].get<double>(),
                row["protect_cost"].get<double>(), row["protect_random_cost"].get<double>(),
                row["coverage"].get<double>());
    std::fflush(stdout);
    out["maps"].push_back(row);
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
