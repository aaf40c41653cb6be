// Real-time factor of the in-process world (centibots::world) on the largest shipped map:
// N robots drive to random waypoints at 10 Hz physics with congestion on, the radio mesh is
// recomputed every sim second, and every robot reports 100 bytes a second to the base station.
// Prints one line per N and, last, one JSON object (scripts/bench/world reads it).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "centibots/common/map_io.hpp"
#include "centibots/world/world.hpp"

namespace cw = centibots::world;

namespace {

struct MapChoice {
  std::string path;
  centibots::OccupancyGrid grid;
  std::size_t free_cells = 0;
};

/// The map with the most free cells in `dir` ("largest" as the maps README counts it).
MapChoice largest_map(const std::string& dir) {
  MapChoice best;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    auto grid = centibots::load_map_server(entry.path().string());
    if (!grid) {
      std::cerr << "skipping " << grid.error().to_string() << "\n";
      continue;
    }
    std::size_t free_cells = 0;
    for (const auto v : grid->data()) free_cells += (v >= 0 && v < 50) ? 1 : 0;
    if (free_cells > best.free_cells)
      best = {entry.path().string(), std::move(grid).value(), free_cells};
  }
  return best;
}

/// A waypoint in straight line of sight, as a planner would give: a random heading, short of
/// the first wall that a disc of `radius_m` driving that way would touch (five parallel rays
/// across the body's width).
Eigen::Vector2d random_goal(const cw::World& w, const Eigen::Vector2d& from, double radius_m,
                            centibots::Rng& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double a = 2.0 * M_PI * unit(rng);
  const Eigen::Vector2d dir(std::cos(a), std::sin(a));
  const Eigen::Vector2d side(-dir.y(), dir.x());
  double free_m = 15.0;
  for (const double k : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    free_m = std::min(free_m, w.walls().cast_ray(from + k * radius_m * side, dir, 15.0));
  }
  const double d = std::max(0.0, free_m - radius_m - 0.2) * unit(rng);
  return from + d * dir;
}

/// CPU time of this thread: the world is single-threaded, so this is what a step costs even
/// when other jobs share the machine (wall-clock figures are reported beside it).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Result {
  double rtf = 0.0;       ///< sim time / thread CPU time
  double rtf_wall = 0.0;  ///< sim time / wall time
  double setup_s = 0.0;
  double moved_fraction = 0.0;
  std::uint64_t delivered = 0;
  std::uint64_t dropped = 0;
  int components = 0;
};

Result run(const centibots::OccupancyGrid& grid, int robots, int mappers, double warmup_s,
           double measure_s) {
  const auto t0 = std::chrono::steady_clock::now();
  cw::WorldConfig config;  // defaults: 10 Hz, congestion on, 1 s connectivity period
  config.ooi.enabled = true;
  auto created = cw::World::create({grid, config, 42});
  if (!created) throw std::runtime_error(created.error().message);
  cw::World& w = **created;
  centibots::Rng rng = centibots::make_rng(42, "bench.world");
  // By default six mappers with lasers, as in the paper; the rest are searchers.
  for (int i = 0; i < robots; ++i) {
    const cw::RobotTypeConfig type = i < mappers ? cw::pioneer2() : cw::amigobot();
    auto pose = w.sample_free_pose(type.radius_m, rng);
    if (!pose) throw std::runtime_error(pose.error().message);
    if (!w.add_robot(static_cast<cw::RobotId>(i), type, *pose)) throw std::runtime_error("add");
  }
  const auto base = config.base_stations.front().id;
  const int ticks_per_s = static_cast<int>(std::lround(config.physics_hz));
  std::vector<Eigen::Vector2d> last(static_cast<std::size_t>(robots));
  std::vector<int> stuck(static_cast<std::size_t>(robots), 0);
  const auto drive_tick = [&](std::uint64_t tick) {
    for (int i = 0; i < robots; ++i) {
      const auto id = static_cast<cw::RobotId>(i);
      const auto s = w.robot(id);
      auto& st = stuck[static_cast<std::size_t>(i)];
      st = s->bumped ? st + 1 : 0;
      if (s->waypoints_done || st > 3 * ticks_per_s) {
        w.set_waypoints(id, {random_goal(w, s->pose.position(), i < mappers ? 0.25 : 0.14, rng)});
        st = 0;
      }
      if (static_cast<int>(tick % static_cast<std::uint64_t>(ticks_per_s)) == i % ticks_per_s) {
        w.send(cw::RadioFrame{id, base, 1, std::vector<std::uint8_t>(100, 0), {}});
      }
    }
    w.step();
    (void)w.take_delivered();
  };
  const auto warm_ticks = static_cast<std::uint64_t>(warmup_s * ticks_per_s);
  for (std::uint64_t k = 0; k < warm_ticks; ++k) drive_tick(w.tick());
  for (int i = 0; i < robots; ++i)
    last[static_cast<std::size_t>(i)] = w.robot(static_cast<cw::RobotId>(i))->pose.position();
  const auto t1 = std::chrono::steady_clock::now();
  const double cpu1 = thread_cpu_s();
  const double sim_start = w.time_s();
  const auto measure_ticks = static_cast<std::uint64_t>(measure_s * ticks_per_s);
  for (std::uint64_t k = 0; k < measure_ticks; ++k) drive_tick(w.tick());
  const auto t2 = std::chrono::steady_clock::now();
  const double cpu2 = thread_cpu_s();
  Result r;
  r.rtf = (w.time_s() - sim_start) / (cpu2 - cpu1);
  r.rtf_wall = (w.time_s() - sim_start) / std::chrono::duration<double>(t2 - t1).count();
  r.setup_s = std::chrono::duration<double>(t1 - t0).count();
  int moved = 0;
  for (int i = 0; i < robots; ++i) {
    const auto p = w.robot(static_cast<cw::RobotId>(i))->pose.position();
    moved += (p - last[static_cast<std::size_t>(i)]).norm() > 0.5 ? 1 : 0;
  }
  r.moved_fraction = static_cast<double>(moved) / robots;
  const auto total = w.radio().total_stats();
  r.delivered = w.radio().frames_delivered();
  r.dropped = total.dropped_total();
  r.components = w.radio().connectivity().component_count();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"world_bench: real-time factor of the in-process world"};
  std::string maps_dir = std::string(CENTIBOTS_SOURCE_DIR) + "/../shared/maps";
  std::vector<int> counts{100, 1000, 10000};
  int mappers = 6;
  double scale = 1.0;
  app.add_option("--maps", maps_dir, "folder of map_server maps; the largest is used");
  app.add_option("--robots", counts, "robot counts to measure");
  app.add_option("--scale", scale, "multiplies the measured sim durations");
  app.add_option("--mappers", mappers, "how many of the robots are laser mappers");
  CLI11_PARSE(app, argc, argv);

  const MapChoice map = largest_map(maps_dir);
  if (map.free_cells == 0) {
    std::cerr << "no usable map in " << maps_dir << "\n";
    return 1;
  }
  std::cout << "map " << map.path << " (" << map.grid.width() << " x " << map.grid.height()
            << " cells, " << map.free_cells << " free)\n";
  std::string json = "{";
  std::string wall_json;
  for (const int n : counts) {
    // Long enough to cover many connectivity updates and to reach the steady state: at 1000
    // robots a 30 s window read 175-184 where 150 s and 300 s windows read 223-226 (quiet
    // machine, 2026-12-17), the first half minute of goals and page faults weighing on it.
    const double measure_s = scale * (n <= 100 ? 120.0 : n <= 1000 ? 150.0 : 30.0);
    const Result r = run(map.grid, n, mappers, 5.0, measure_s);
    std::printf(
        "robots %d: rtf %.1f by CPU time, %.1f by wall clock (setup %.2f s, %.0f%% moved "
        "> 0.5 m, %llu frames delivered, %llu dropped, %d radio components)\n",
        n, r.rtf, r.rtf_wall, r.setup_s, 100.0 * r.moved_fraction,
        static_cast<unsigned long long>(r.delivered), static_cast<unsigned long long>(r.dropped),
        r.components);
    json += "\"rtf_" + std::to_string(n) + "\": " + std::to_string(r.rtf) + ", ";
    wall_json += "\"rtf_wall_" + std::to_string(n) + "\": " + std::to_string(r.rtf_wall) + ", ";
  }
  json += wall_json;
  json +=
      "\"relay_frames_per_s\": null, \"rtf_200_processes\": null, "
      "\"note\": \"relay_frames_per_s and rtf_200_processes need the sim_world process; rtf_N "
      "is sim time over the world thread's CPU time (robust to other load), rtf_wall_N over "
      "wall time\", \"mappers\": " +
      std::to_string(mappers) + ", \"map\": \"" +
      std::filesystem::path(map.path).filename().string() + "\"}";
  std::fflush(stdout);
  std::cout << json << std::endl;
  return 0;
}
