// spare_tool: SPARE on a map file alone. Builds the TG, places robots for one mission and
// writes tg.json, placements_<mission>.json, tg.graphml and the figure PNGs into --out.
//   spare_tool --map config/buildings/office.yaml --mission search --robots 100 --out /tmp/s
// Bad input: one line on stderr, exit status 2.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "centibots/common/map_io.hpp"
#include "centibots/spare/coverage.hpp"
#include "centibots/spare/draw.hpp"
#include "centibots/spare/export.hpp"
#include "centibots/spare/planner.hpp"

namespace {
using namespace centibots;
using namespace centibots::spare;

int fail(const std::string& message) {
  std::cerr << "spare_tool: " << message << "\n";
  return 2;
}

std::optional<Eigen::Vector2d> parse_point(const std::string& text, const std::string& flag, std::string& err) {
  if (text.empty()) return std::nullopt;
  std::istringstream s(text);
  double x = 0;
  double y = 0;
  char comma = 0;
  if (!(s >> x >> comma >> y) || comma != ',' || !(s >> std::ws).eof()) {
    err = flag + ": expected x,y in metres, got '" + text + "'";
    return std::nullopt;
  }
  return Eigen::Vector2d(x, y);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SPARE task inference on a map_server map: TG, placements, drawings"};
  std::string map_path;
  std::string mission = "search";
  int robots = 100;
  std::string ooi_text;
  std::string cc_text;
  std::uint64_t seed = 1;
  std::string out_dir = "spare_out";
  std::string config_path;
  std::optional<double> deadline_ms;
  app.add_option("--map", map_path, "map_server YAML")->required();
  app.add_option("--mission", mission, "search, protect or another mission of the config");
  app.add_option("--robots", robots, "desired number of robots N_R*");
  app.add_option("--ooi", ooi_text, "OOI position x,y (metres)");
  app.add_option("--command-center", cc_text, "command centre position x,y (metres)");
  app.add_option("--seed", seed, "master seed");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--config", config_path, "SPARE YAML (weights, graph and annealing settings)");
  app.add_option("--deadline-ms", deadline_ms, "stop annealing after this long, keeping the best so far");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return fail(e.what());
  }
  std::string err;
  const auto ooi = parse_point(ooi_text, "--ooi", err);
  if (!err.empty()) return fail(err);
  const auto cc = parse_point(cc_text, "--command-center", err);
  if (!err.empty()) return fail(err);
  if (robots < 1) return fail("--robots: must be >= 1, got " + std::to_string(robots));

  SpareConfig config;
  if (!config_path.empty()) {
    auto c = load_spare_config(config_path);
    if (!c) return fail(c.error());
    config = *c;
  }
  if (!config.missions.contains(mission)) return fail("--mission: unknown mission '" + mission + "'");
  auto grid = load_map_server(map_path);
  if (!grid) return fail(grid.error().to_string());
  for (const auto& [p, flag] : {std::pair{ooi, "--ooi"}, std::pair{cc, "--command-center"}}) {
    if (p && !grid->is_free(grid->cell_at(*p))) return fail(std::string(flag) + ": the point is not in free space");
  }
  auto planner = Planner::create(*grid, config, cc);
  if (!planner) return fail(map_path + ": " + planner.error().message);

  PlaceRequest rq;
  rq.mission = mission;
  rq.robots = robots;
  rq.ooi_m = ooi;
  rq.command_center_m = cc;
  rq.seed = seed;
  if (deadline_ms) {
    rq.stop.deadline = std::chrono::steady_clock::now() +
                       std::chrono::microseconds(static_cast<long>(*deadline_ms * 1000.0));
  }
  auto placed = planner->place(rq);
  if (!placed) return fail(placed.error().message);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(out_dir + ": cannot create folder: " + ec.message());
  const std::string dir = out_dir + "/";
  const TopoGraph& tg = planner->graph();
  nlohmann::json tg_json = graph_to_json(tg, planner->facts());
  tg_json["map"] = map_path;
  tg_json["resolution_m"] = grid->resolution_m();
  std::vector<std::optional<std::string>> errors;
  errors.push_back(write_text_file(dir + "tg.json", tg_json.dump(1)));
  nlohmann::json pj = placement_to_json(tg, *placed);
  pj["seed"] = seed;
  pj["robots"] = robots;
  errors.push_back(write_text_file(dir + "placements_" + mission + ".json", pj.dump(1)));
  errors.push_back(write_text_file(dir + "tg.graphml", graph_to_graphml(tg, planner->facts(), {*placed})));
  DrawRequest d;
  d.skeleton = &planner->build().skeleton;
  d.graph = &tg;
  d.facts = &planner->facts();
  d.ooi_m = ooi;
  d.command_center_m = cc;
  d.figure = Figure::kSkeleton;
  errors.push_back(draw_png(planner->build().work_grid, d, dir + "fig4_skeleton.png"));
  for (const auto& [fig, name] : {std::pair{Figure::kGraph, "fig5_tg.png"}, std::pair{Figure::kComponents, "fig6_components.png"},
                                  std::pair{Figure::kAdded, "fig7_added.png"}}) {
    d.figure = fig;
    errors.push_back(draw_png(*grid, d, dir + name));
  }
  d.figure = Figure::kPlacements;
  d.placements = placed->vertices;
  d.backbone = placed->backbone;
  errors.push_back(draw_png(*grid, d, dir + "placements_" + mission + ".png"));
  for (const auto& e : errors) {
    if (e) return fail(*e);
  }

  int corridors = 0;
  int added = 0;
  for (const TgVertex& v : tg.vertices()) {
    corridors += v.type == AreaType::kCorridor ? 1 : 0;
    added += v.kind == VertexKind::kAdded ? 1 : 0;
  }
  std::vector<Eigen::Vector2d> views;
  for (const int v : placed->vertices) views.push_back(tg.vertex(v).position_m);
  const double coverage = camera_coverage(*grid, views, config.costs.sensor_range_m, cc, config.graph.robot_radius_m).fraction();
  std::printf("map        %s: %d x %d cells at %.3f m\n", map_path.c_str(), grid->width(), grid->height(), grid->resolution_m());
  std::printf("TG         %d vertices (%d identified, %d after filtering, %d added, %d for coverage), %d edges, %d corridor vertices\n",
              tg.vertex_count(), planner->build().identified_vertices, planner->build().filtered_vertices, added,
              planner->build().coverage_vertices,
              tg.edge_count(), corridors);
  std::printf("facts      max degree %d, %d articulation points, connected %s; built in %.1f ms (+%.1f ms visibility)\n",
              planner->facts().max_degree(), planner->facts().articulation_count(),
              planner->facts().connected() ? "yes" : "no", planner->build_ms(), planner->visibility_ms());
  std::printf("mission    %s, %d robots wanted, %zu placed, seed %llu\n", mission.c_str(), robots,
              placed->vertices.size(), static_cast<unsigned long long>(seed));
  std::printf("cost       %.1f (random %.1f, greedy %.1f), annealing %.2f ms%s\n", placed->cost, placed->random_cost,
              placed->greedy_cost, placed->anneal_ms, placed->deadline_reached ? " (deadline reached)" : "");
  std::printf("costs      ");
  for (int i = 0; i < kCostCount; ++i) {
    if (config.missions.at(mission)[static_cast<std::size_t>(i)] != 0) std::printf("c%d=%.0f ", i + 1, placed->breakdown[static_cast<std::size_t>(i)]);
  }
  std::printf("\ncoverage   %.3f of reachable free cells within %.1f m in line of sight\n", coverage,
              config.costs.sensor_range_m);
  if (!placed->backbone.empty()) std::printf("backbone   %zu vertices\n", placed->backbone.size());
  std::printf("written    %s{tg.json,tg.graphml,placements_%s.json,placements_%s.png,fig4..7*.png}\n", dir.c_str(),
              mission.c_str(), mission.c_str());
  return 0;
}
