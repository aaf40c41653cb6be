// Diagnostic for the mission bench (issue 5): plans paths between random free points of a map
// with the robot's own planner, inflated as the twin inflates it (body radius + margin), and
// measures how close the planned polylines (the legs the waypoint follower drives) pass to
// the real walls: the squares of the map's non-free cells, as sim_world's WallMap sees them.
// A leg closer than the body radius makes the robot bump (and stall) on a wall corner.
// With --drive it also drives one AmigoBot body along each planned path in sim_world (its
// waypoint follower, its collision checks) from goal to goal, and counts the wall bumps, the
// closest the body's centre came to a wall and the mean speed (issue 5: corner speed);
// path_speed_mps is the planned polylines' length over the time of the legs that ended on
// their goal (a stuck body's rocking and restart count in neither). The body's battery is
// made to outlast the run (400 legs drained a charge: the body stopped for good).
// Prints one JSON line.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "centibots/common/inflation.hpp"
#include "centibots/common/map_io.hpp"
#include "centibots/common/wall_distance.hpp"
#include "centibots/robot/path_planner.hpp"
#include "centibots/world/robot_type.hpp"
#include "centibots/world/world.hpp"

namespace {
using centibots::CellIndex;
using centibots::OccupancyGrid;
using centibots::wall_distance_m;

/// The smallest wall distance along the polyline start -> waypoints (1 cm samples).
double polyline_clearance(const OccupancyGrid& g, const Eigen::Vector2d& start,
                          const std::vector<Eigen::Vector2d>& wps, int window) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d a = start;
  for (const auto& b : wps) {
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int i = 0; i <= steps; ++i) best = std::min(best, wall_distance_m(g, a + (b - a) * (double(i) / steps), window));
    a = b;
  }
  return best;
}

double turn_sum(const Eigen::Vector2d& start, const std::vector<Eigen::Vector2d>& wps) {
  double sum = 0.0;
  Eigen::Vector2d prev = start;
  for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
    const Eigen::Vector2d in = wps[i] - prev, out = wps[i + 1] - wps[i];
    sum += std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
    prev = wps[i];
  }
  return sum;
}

/// What --drive measured: the body driven from goal to goal along planned paths.
struct DriveStats {
  int legs = 0;
  int legs_with_bump = 0;
  int clipped_legs = 0;             ///< planned polyline closer to a wall than the body radius
  int clipped_legs_with_bump = 0;
  int bump_ticks = 0;
  int stuck_legs = 0;  ///< pressed against a wall 5 s (or 2000 s on one leg): restarted at the leg's goal
  double drive_s = 0.0;
  double drove_m = 0.0;
  double min_clearance_m = 1e9;  ///< of the body's centre from the nearest wall square
  /// Legs that ended on their goal (not stuck): their planned polylines' length and time.
  /// path_m / path_s is the speed along the path, which counts neither a stuck body's
  /// rocking nor its restart.
  int done_legs = 0;
  double path_m = 0.0;
  double path_s = 0.0;
};

/// Drives one body of `type` through `goals` in sim_world (no other robots): plans each leg
/// from where the body stands, hands the waypoints to the world's follower, steps until done.
DriveStats drive(const OccupancyGrid& raw, const centibots::robot::PathPlanner& planner,
                 const centibots::world::RobotTypeConfig& type,
                 const std::vector<Eigen::Vector2d>& goals, int window, bool verbose) {
  using namespace centibots::world;
  DriveStats out;
  World::Params params{raw, WorldConfig{}, 1};
  params.config.congestion = false;
  auto world = World::create(std::move(params));
  if (!world || goals.empty()) return out;
  World& w = **world;
  RobotId id = 1;
  if (!w.add_robot(id, type, {goals[0].x(), goals[0].y(), 0.0})) return out;
  for (std::size_t i = 1; i < goals.size(); ++i) {
    const Eigen::Vector2d here = w.robot(id)->pose.position();
    auto path = planner.plan(here, goals[i]);
    if (!path) continue;
    ++out.legs;
    const bool clips = polyline_clearance(raw, here, path->waypoints_m, window) < type.radius_m;
    out.clipped_legs += clips ? 1 : 0;
    w.set_waypoints(id, path->waypoints_m);
    double poly_m = 0.0;
    Eigen::Vector2d a = here;
    for (const auto& b : path->waypoints_m) poly_m += (b - a).norm(), a = b;
    bool stuck = false;
    bool bumped = false;
    const double t0 = w.time_s();
    Eigen::Vector2d prev = here;
    int still_ticks = 0;  // a body pressed against a wall: the brain would back off; here the
                          // leg ends and the next starts from a fresh body at its goal
    for (int k = 0; k < 20000; ++k) {
      w.step();
      const RobotState s = *w.robot(id);
      const double moved = (s.pose.position() - prev).norm();
      out.drove_m += moved;
      prev = s.pose.position();
      out.min_clearance_m = std::min(out.min_clearance_m, wall_distance_m(raw, prev, window));
      if (s.bumped_wall) {
        if (!bumped && verbose) {
          std::cerr << "bump leg " << i << " at " << prev.transpose() << " yaw " << s.pose.yaw_rad
                    << " from " << here.transpose() << " wps:";
          for (auto& q : path->waypoints_m) std::cerr << " (" << q.x() << "," << q.y() << ")";
          std::cerr << "\n";
        }
        ++out.bump_ticks, bumped = true;
      }
      if (s.waypoints_done) break;
      still_ticks = moved < 1e-3 && s.bumped_wall ? still_ticks + 1 : 0;
      if (still_ticks >= 50 || k + 1 == 20000) {
        ++out.stuck_legs;
        stuck = true;
        if (verbose) {
          std::cerr << "stuck leg " << i << " at " << prev.transpose() << " yaw " << w.robot(id)->pose.yaw_rad
                    << " from " << here.transpose() << " wps:";
          for (auto& q : path->waypoints_m) std::cerr << " (" << q.x() << "," << q.y() << ")";
          std::cerr << "\n";
        }
        w.kill(id);
        if (!w.add_robot(++id, type, {goals[i].x(), goals[i].y(), 0.0})) return out;
        break;
      }
    }
    out.drive_s += w.time_s() - t0;
    if (!stuck) {
      ++out.done_legs;
      out.path_m += poly_m;
      out.path_s += w.time_s() - t0;
    }
    if (bumped) ++out.legs_with_bump;
    if (bumped && clips) ++out.clipped_legs_with_bump;
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Clearance of the robot planner's planned lines from the real walls"};
  std::string map = CENTIBOTS_SOURCE_DIR "/config/buildings/office.yaml";
  double radius_m = 0.14, margin_m = 0.06;
  int pairs = 400;
  unsigned seed = 1;
  bool drive_paths = false;
  bool verbose = false;
  double tolerance_m = -1.0;
  app.add_option("--map", map, "map_server YAML");
  app.add_option("--radius", radius_m, "body radius, m (amigobot: 0.14)");
  app.add_option("--margin", margin_m, "inflation beyond the radius, m (the twin: 0.06)");
  app.add_option("--pairs", pairs, "random start/goal pairs");
  app.add_option("--seed", seed, "seed");
  app.add_flag("--drive", drive_paths, "also drive an AmigoBot along the paths in sim_world");
  app.add_flag("--verbose", verbose, "--drive: print each leg's first wall bump to stderr");
  app.add_option("--tolerance", tolerance_m, "waypoint tolerance for --drive, m (default: the type's)");
  CLI11_PARSE(app, argc, argv);
  auto raw = centibots::load_map_server(map);
  if (!raw) {
    std::cerr << "map: " << raw.error().message << "\n";
    return 1;
  }
  const centibots::robot::PathPlanner planner(centibots::inflate_obstacles(*raw, radius_m + margin_m));
  const OccupancyGrid& inflated = planner.grid();
  std::vector<CellIndex> free;
  for (int y = 0; y < inflated.height(); ++y)
    for (int x = 0; x < inflated.width(); ++x)
      if (inflated.is_free({x, y})) free.push_back({x, y});
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
  const int window = static_cast<int>(std::ceil(3.0 * radius_m / raw->resolution_m()));
  std::vector<Eigen::Vector2d> goals;
  int planned = 0, clipped = 0;
  double min_clear = 1e9, sum_clear = 0.0, sum_wps = 0.0, sum_turn = 0.0, sum_poly = 0.0, sum_cells = 0.0;
  for (int i = 0; i < pairs; ++i) {
    const Eigen::Vector2d s = inflated.cell_center(free[pick(rng)]);
    const Eigen::Vector2d t = inflated.cell_center(free[pick(rng)]);
    goals.push_back(t);
    auto path = planner.plan(s, t);
    if (!path) continue;
    ++planned;
    const double c = polyline_clearance(*raw, s, path->waypoints_m, window);
    if (c < radius_m) ++clipped;
    min_clear = std::min(min_clear, c);
    sum_clear += c;
    sum_wps += static_cast<double>(path->waypoints_m.size());
    sum_turn += turn_sum(s, path->waypoints_m);
    double poly = 0.0;
    Eigen::Vector2d a = s;
    for (const auto& b : path->waypoints_m) poly += (b - a).norm(), a = b;
    sum_poly += poly;
    sum_cells += path->length_m;
  }
  const double n = std::max(planned, 1);
  std::cout << "{\"pairs\": " << pairs << ", \"planned\": " << planned << ", \"clipped\": " << clipped
            << ", \"clipped_fraction\": " << clipped / n << ", \"min_clearance_m\": " << min_clear
            << ", \"mean_min_clearance_m\": " << sum_clear / n << ", \"mean_waypoints\": " << sum_wps / n
            << ", \"mean_turn_rad\": " << sum_turn / n << ", \"polyline_over_cell_length\": " << sum_poly / sum_cells;
  if (drive_paths) {
    auto type = centibots::world::amigobot();
    type.radius_m = radius_m;
    type.battery.capacity_j *= 1000.0;  // 400 legs outlast a charge: the body would stop
    if (tolerance_m > 0.0) type.waypoint_tolerance_m = tolerance_m;
    const DriveStats d = drive(*raw, planner, type, goals, window, verbose);
    std::cout << ", \"drive\": {\"legs\": " << d.legs << ", \"legs_with_wall_bump\": " << d.legs_with_bump
              << ", \"clipped_legs\": " << d.clipped_legs
              << ", \"clipped_legs_with_wall_bump\": " << d.clipped_legs_with_bump
              << ", \"wall_bump_ticks\": " << d.bump_ticks << ", \"stuck_legs\": " << d.stuck_legs
              << ", \"drive_s\": " << d.drive_s << ", \"drove_m\": " << d.drove_m
              << ", \"mean_speed_mps\": " << d.drove_m / std::max(d.drive_s, 1e-9)
              << ", \"min_centre_clearance_m\": " << d.min_clearance_m << ", \"done_legs\": " << d.done_legs
              << ", \"path_speed_mps\": " << d.path_m / std::max(d.path_s, 1e-9) << "}";
  }
  std::cout << "}\n";
  return 0;
}
