// SPARE benchmark (issue 3, item 2): per map, TG build time, annealing times, costs against
// random and best-of-20, and camera coverage. A row per map, then one JSON line.
//   bench_spare [--config FILE] [--quick] [--mission search|protect] [--placements] [--repeat N]
//               [--seeds N] MAP.yaml...
// --placements: also, on stderr, per map, mission and timed seed, the exact cost (hex) and a
// hash of the placements, to check that a speed-up leaves every result bit for bit the same.
// --repeat N: each timed seed annealed N times, its time the fastest run's (on a shared
// machine; for a profiler, the annealing then dominates the run).
// --seeds N: seeds 1..N timed (7 when absent; s_med7 and s_worst7 are then over N seeds);
// with --placements, the per-seed costs for a median gap over more seeds.
// --legacy-reference: s_best_all is the best of the 60 long runs the reference took until
// session 14 (these 20, 20 single runs, 20 without greedy_parent); the JSON's best_of_20
// stays the (20 long runs of the config's pipeline). Without it s_best_all is s_best20.
// s_mv/ms: the search's moves (AnnealResult::moves: picks, toggles and subsets the descents
// try) per ms of all threads' CPU time, the median over the timed seeds: the annealer's
// throughput, which a speed-up that keeps every placement raises.
// sa_*_ms is the annealer's critical path in thread CPU time (AnnealResult::critical_cpu_ms:
// with annealing.threads 1, the caller's thread CPU time); the row also shows the wall time
// (*_w) and all threads' CPU time (sa_s_all, sa_p_all).
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdint>
#include <cstdlib>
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

// Thread CPU time: the machine is shared, and wall time would measure the neighbours too.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

// All threads' CPU time (the annealer's workers too, annealing.threads).
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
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
  bool quick = false;  // --quick: skip the 20 long runs (best_of_20 = the short run)
  bool placements = false;
  bool legacy_reference = false;  // --legacy-reference: see the reference below
  int repeat = 1;
  int seeds = 7;
  // --mission NAME: anneal only that mission (for a profiler: callgrind --toggle-collect on
  // anneal then counts one mission's instructions; the other's columns show 0)
  std::vector<std::string> missions = {"search", "protect"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--placements") {
      placements = true;
    } else if (a == "--legacy-reference") {
      legacy_reference = true;
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--seeds" && i + 1 < argc) {
      seeds = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--mission" && i + 1 < argc) {
      missions = {argv[++i]};
      if (missions[0] != "search" && missions[0] != "protect") {
        std::fprintf(stderr, "bench_spare: --mission must be search or protect, got %s\n", missions[0].c_str());
        return 2;
      }
    } else if (a == "--config" && i + 1 < argc) {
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
  // CPU columns are thread CPU time (the figures; sa_*_ms along the annealer's
  // critical path); *_w columns are wall time; *_all all threads' CPU time.
  std::printf("%-16s %9s %5s %6s %7s %7s %8s %8s %8s %8s %9s %9s %9s %9s %8s %6s %8s %8s %8s %8s %8s %6s %8s %8s %10s %8s\n", "map", "cells", "nodes",
              "robots", "tg_ms", "tg_w", "sa_s_ms", "sa_s_w", "sa_p_ms", "sa_p_w", "search", "s_random", "s_best20",
              "protect", "p_random", "cover", "s_greedy", "p_greedy", "s_med7", "s_worst7", "tg_cover", "placed", "sa_s_all", "sa_p_all", "s_best_all", "s_mv/ms");
  for (const std::string& path : maps) {
    auto grid = load_map_server(path);
    if (!grid) {
      std::fprintf(stderr, "bench_spare: %s\n", grid.error().to_string().c_str());
      return 2;
    }
    const std::string name = std::filesystem::path(path).stem().string();
    // tg_ms: skeleton, TG and graph facts (all-pairs paths, articulation points), timed alone.
    double tg_cpu_ms = 0.0;
    double tg_wall_ms = 0.0;
    {
      const double t0 = cpu_ms();
      const double w0 = wall_ms();
      auto built = build_topo_graph(*grid, cfg.graph);
      if (built) {
        const GraphFacts facts(built->graph);
        tg_cpu_ms = cpu_ms() - t0;
        tg_wall_ms = wall_ms() - w0;
      }
    }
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
    row["name"] = name;  // exactly the keys; the extras are printed in the row
    row["cells"] = grid->cell_count();
    row["tg_nodes"] = tg.vertex_count();
    // TG construction and graph facts; the visibility for c5 is timed apart (per map, once).
    row["tg_ms"] = tg_cpu_ms;
    nlohmann::json extra;
    extra["robots"] = rq.robots;
    extra["visibility_ms"] = planner->visibility_ms();
    for (const std::string mission : {"search", "protect"}) {
      if (std::find(missions.begin(), missions.end(), mission) == missions.end()) {
        for (const std::string& k : {"sa_" + mission + "_ms", mission + "_cost", mission + "_random_cost"}) row[k] = 0.0;
        for (const std::string& k : {"sa_" + mission + "_wall_ms", "sa_" + mission + "_total_cpu_ms", mission + "_greedy_cost", mission + "_median7_cost",
                                    mission + "_worst7_cost"}) {
          extra[k] = 0.0;
        }
        extra[mission + "_placed"] = 0;
        extra[mission + "_moves_per_ms"] = 0.0;
        if (mission == "search") {
          row["best_of_20_search_cost"] = 0.0;
          row["coverage"] = 0.0;
          extra["tg_coverage"] = 0.0;
          extra["search_best_all_cost"] = 0.0;
        }
        continue;
      }
      rq.mission = mission;
      auto model = planner->model_for(rq);
      if (!model) {
        std::fprintf(stderr, "bench_spare: %s\n", model.error().message.c_str());
        return 2;
      }
      std::vector<double> times;
      std::vector<double> walls;
      std::vector<double> totals;
      std::vector<double> rates;  // moves (AnnealResult::moves) per ms of all threads' CPU time
      std::vector<double> costs;
      AnnealResult first;
      for (int s = 1; s <= seeds; ++s) {
        double cpu = 0.0;
        double wall = 0.0;
        double total = 0.0;
        Expected<AnnealResult, SpareError> r = AnnealResult{};
        for (int k = 0; k < repeat; ++k) {  // the fastest of `repeat` identical runs
          const double p0 = process_cpu_ms();
          const double w0 = wall_ms();
          r = anneal(**model, cfg.annealing, static_cast<std::uint64_t>(s));
          // With annealing.threads > 1 the caller's thread CPU time misses the workers and the
          // process's adds them up: the annealer's critical path (the longest thread of each
          // parallel stage, in thread CPU time) is the call's time on idle cores; with one
          // thread it is the caller's thread CPU time, as before.
          const double c = r->critical_cpu_ms;
          cpu = k == 0 ? c : std::min(cpu, c);
          wall = k == 0 ? wall_ms() - w0 : std::min(wall, wall_ms() - w0);
          total = k == 0 ? process_cpu_ms() - p0 : std::min(total, process_cpu_ms() - p0);
        }
        times.push_back(cpu);
        walls.push_back(wall);
        totals.push_back(total);
        rates.push_back(total > 0 ? static_cast<double>(r->moves) / total : 0.0);
        costs.push_back(r->cost);
        if (placements) {
          std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the placed vertex ids
          for (const int v : r->placements) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ULL;
          std::fprintf(stderr, "placements %s %s seed %d cost %a robots %zu hash %016llx moves %ld\n", name.c_str(),
                       mission.c_str(), s, r->cost, r->placements.size(), static_cast<unsigned long long>(h), r->moves);
        }
        if (s == 1) first = *r;
      }
      row["sa_" + mission + "_ms"] = median(times);
      extra["sa_" + mission + "_wall_ms"] = median(walls);
      extra["sa_" + mission + "_total_cpu_ms"] = median(totals);
      extra[mission + "_moves_per_ms"] = median(rates);
      extra[mission + "_median7_cost"] = median(costs);  // seed 1 alone can be lucky
      extra[mission + "_worst7_cost"] = *std::max_element(costs.begin(), costs.end());
      row[mission + "_cost"] = first.cost;
      extra[mission + "_placed"] = static_cast<int>(first.placements.size());
      row[mission + "_random_cost"] = random_baseline(**model, 1).cost;
      extra[mission + "_greedy_cost"] = greedy_baseline(**model).cost;
      if (mission == "search") {
        // The reference, as the issue defines it: the best of 20 long, differently seeded runs
        // (seeds 101..120) of the config's pipeline. Long: 20x the levels, each with at least
        // the paper's n picks (picks_per_vertex >= 1, min_moves >= 20,000), so a lighter
        // annealing schedule in the config does not weaken the yardstick it is measured by, and
        // at least the local search of the shipped config (3 kicks per robot, 20,000 toggles)
        // after it; on willow_garage that is 100x the shipped config's annealing picks. The
        // seed-1 run competes too (a gap is never negative). Until session 14 the reference
        // also took 20 long single runs and 20 long runs without greedy_parent (60 runs of
        // three pipelines); --legacy-reference adds them again, for comparison (s_best_all).
        AnnealOptions longer = cfg.annealing;
        longer.cooling_steps *= 20;
        longer.picks_per_vertex = std::max(longer.picks_per_vertex, 1.0);
        longer.min_moves = std::max(longer.min_moves, 20000);
        longer.kicks_per_robot = std::max(longer.kicks_per_robot, 3.0);
        longer.min_kick_moves = std::max(longer.min_kick_moves, 20000L);
        AnnealOptions single = longer;
        single.crossover_parents = 1;
        AnnealOptions random_parents = longer;
        random_parents.greedy_parent = false;
        double best = first.cost;
        double best_all = first.cost;
        for (int s = 101; s <= (quick ? 100 : 120); ++s) {
          const auto seed = static_cast<std::uint64_t>(s);
          best = std::min(best, anneal(**model, longer, seed)->cost);
          if (!legacy_reference) continue;
          best_all = std::min(best_all, anneal(**model, single, seed)->cost);
          if (longer.crossover_parents > 1 && longer.greedy_parent) {
            best_all = std::min(best_all, anneal(**model, random_parents, seed)->cost);
          }
        }
        extra["search_best_all_cost"] = std::min(best, best_all);
        row["best_of_20_search_cost"] = best;
        std::vector<Eigen::Vector2d> views;
        for (const int v : first.placements) views.push_back(tg.vertex(v).position_m);
        row["coverage"] = camera_coverage(*grid, views, cfg.costs.sensor_range_m, tg.vertex(cc).position_m,
                                          cfg.graph.robot_radius_m)
                              .fraction();
        // What the TG itself sees (every vertex a viewpoint): the ceiling for `coverage`; below
        // 0.98 it is the TG that misses floor, above it the placement.
        std::vector<Eigen::Vector2d> all;
        for (const TgVertex& v : tg.vertices()) all.push_back(v.position_m);
        extra["tg_coverage"] = camera_coverage(*grid, all, cfg.costs.sensor_range_m, tg.vertex(cc).position_m,
                                               cfg.graph.robot_radius_m)
                                   .fraction();
      }
    }
    std::printf("%-16s %9zu %5d %6d %7.1f %7.1f %8.2f %8.2f %8.2f %8.2f %9.0f %9.0f %9.0f %9.0f %8.0f %6.3f %8.0f %8.0f %8.0f %8.0f %8.3f %6d %8.2f %8.2f %10.0f %8.0f\n",
                name.c_str(), grid->cell_count(), tg.vertex_count(), rq.robots, row["tg_ms"].get<double>(), tg_wall_ms,
                row["sa_search_ms"].get<double>(), extra["sa_search_wall_ms"].get<double>(),
                row["sa_protect_ms"].get<double>(), extra["sa_protect_wall_ms"].get<double>(), row["search_cost"].get<double>(),
                row["search_random_cost"].get<double>(), row["best_of_20_search_cost"].get<double>(),
                row["protect_cost"].get<double>(), row["protect_random_cost"].get<double>(),
                row["coverage"].get<double>(), extra["search_greedy_cost"].get<double>(),
                extra["protect_greedy_cost"].get<double>(), extra["search_median7_cost"].get<double>(),
                extra["search_worst7_cost"].get<double>(), extra["tg_coverage"].get<double>(),
                extra["search_placed"].get<int>(), extra["sa_search_total_cpu_ms"].get<double>(),
                extra["sa_protect_total_cpu_ms"].get<double>(),
                extra["search_best_all_cost"].get<double>(), extra["search_moves_per_ms"].get<double>());
    std::fflush(stdout);
    out["maps"].push_back(row);
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
