// Files in and out: bad maps and configs give clear errors; JSON, GraphML and PNGs are
// written; the office generator is reproducible.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "centibots/common/map_io.hpp"
#include "centibots/spare/draw.hpp"
#include "centibots/spare/export.hpp"
#include "centibots/spare/planner.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("centibots_spare_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(SpareIo, BadMapFilesNameTheFileAndField) {
  const fs::path d = temp_dir("badmap");
  std::ofstream(d / "m.yaml") << "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  auto missing_image = load_map_server((d / "m.yaml").string());
  ASSERT_FALSE(missing_image);
  EXPECT_EQ(missing_image.error().field, "image");
  EXPECT_NE(missing_image.error().to_string().find("m.yaml"), std::string::npos);
  std::ofstream(d / "n.yaml") << "image: m.pgm\nresolution: -3\norigin: [0, 0, 0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  auto bad_res = load_map_server((d / "n.yaml").string());
  ASSERT_FALSE(bad_res);
  EXPECT_EQ(bad_res.error().field, "resolution");
  fs::remove_all(d);
}

TEST(SpareIo, ConfigErrorsCarryKeyPaths) {
  const fs::path d = temp_dir("cfg");
  std::ofstream(d / "c.yaml") << "spare:\n  graph:\n    robot_radius_m: -1\n    colour: red\n"
                                 "  annealing:\n    cooling_steps: 0\n    window_size: 17\n    kicks_per_robot: -1\n"
                                 "    picks_per_vertex: 0\n    min_kick_moves: -5\n    coverage_window_size: 17\n  missions:\n    patrol:\n      weights: {c11: 1}\n";
  auto c = load_spare_config((d / "c.yaml").string());
  ASSERT_FALSE(c);
  for (const char* key : {"graph.robot_radius_m", "graph.colour", "annealing.cooling_steps", "annealing.window_size",
                          "annealing.kicks_per_robot", "annealing.picks_per_vertex", "annealing.min_kick_moves",
                          "annealing.coverage_window_size", "patrol.weights.c11"}) {
    EXPECT_NE(c.error().find(key), std::string::npos) << key << " not in: " << c.error();
  }
  std::ofstream(d / "ok.yaml") << "sensor_range_m: 4\nmissions:\n  patrol:\n    weights: {c1: -1, c5: 3, c10: 10}\n";
  auto ok = load_spare_config((d / "ok.yaml").string());
  ASSERT_TRUE(ok) << ok.error();
  EXPECT_TRUE(ok->missions.contains("patrol"));  // a new task type
  EXPECT_TRUE(ok->missions.contains("search"));
  EXPECT_EQ(ok->graph.sensor_range_m, 4.0);
  EXPECT_EQ(ok->costs.sensor_range_m, 4.0);
  fs::remove_all(d);
}

TEST(SpareIo, JsonGraphmlAndDrawings) {
  auto planner = Planner::create(test::two_rooms(), SpareConfig{});
  ASSERT_TRUE(planner) << planner.error().message;
  PlaceRequest r;
  r.robots = 4;
  auto p = planner->place(r);
  ASSERT_TRUE(p);
  const nlohmann::json j = graph_to_json(planner->graph(), planner->facts());
  EXPECT_EQ(static_cast<int>(j["vertices"].size()), planner->graph().vertex_count());
  EXPECT_EQ(static_cast<int>(j["edges"].size()), planner->graph().edge_count());
  const nlohmann::json pj = placement_to_json(planner->graph(), *p);
  EXPECT_EQ(pj["vertices"].size(), p->vertices.size());
  EXPECT_EQ(pj["mission"], "search");
  const std::string ml = graph_to_graphml(planner->graph(), planner->facts(), {*p});
  EXPECT_NE(ml.find("<graphml"), std::string::npos);
  EXPECT_NE(ml.find("allocated_search"), std::string::npos);
  const fs::path d = temp_dir("draw");
  DrawRequest q;
  q.graph = &planner->graph();
  q.skeleton = &planner->build().skeleton;
  q.facts = &planner->facts();
  q.placements = p->vertices;
  for (const Figure f : {Figure::kSkeleton, Figure::kGraph, Figure::kComponents, Figure::kAdded, Figure::kPlacements}) {
    const std::string out = (d / ("f" + std::to_string(static_cast<int>(f)) + ".png")).string();
    EXPECT_FALSE(draw_png(planner->build().work_grid, q, out).has_value());
    EXPECT_GT(fs::file_size(out), 100U);
  }
  EXPECT_TRUE(draw_png(planner->build().work_grid, q, "/nonexistent/dir/x.png").has_value());
  fs::remove_all(d);
}

TEST(SpareIo, OfficeGeneratorIsSeededAndConnected) {
  OfficeGeneratorConfig c;
  c.seed = 9;
  const OfficeFloor a = generate_office(c);
  const OfficeFloor b = generate_office(c);
  EXPECT_EQ(a.grid.data(), b.grid.data());
  c.seed = 10;
  EXPECT_NE(generate_office(c).grid.data(), a.grid.data());
  EXPECT_GT(a.room_count, 20);
  EXPECT_GT(a.free_area_m2, 0.75 * c.width_m * c.height_m);
  EXPECT_LT(a.free_area_m2, c.width_m * c.height_m);
  // Every free cell reaches every other (pockets are filled in).
  std::vector<std::uint8_t> seen(a.grid.cell_count(), 0);
  std::size_t start = 0;
  while (!a.grid.is_free(a.grid.cell_of_index(start))) ++start;
  std::vector<std::size_t> st{start};
  seen[start] = 1;
  std::size_t reached = 0;
  while (!st.empty()) {
    const CellIndex q = a.grid.cell_of_index(st.back());
    st.pop_back();
    ++reached;
    for (const CellIndex n : {CellIndex{q.x + 1, q.y}, CellIndex{q.x - 1, q.y}, CellIndex{q.x, q.y + 1}, CellIndex{q.x, q.y - 1}}) {
      if (a.grid.is_free(n) && seen[a.grid.index(n)] == 0) {
        seen[a.grid.index(n)] = 1;
        st.push_back(a.grid.index(n));
      }
    }
  }
  std::size_t free_cells = 0;
  for (std::size_t i = 0; i < a.grid.cell_count(); ++i) free_cells += a.grid.is_free(a.grid.cell_of_index(i)) ? 1 : 0;
  EXPECT_EQ(reached, free_cells);
  ConfigErrors e;
  c.door_width_m = 10.0;
  validate(c, "office", e);
  EXPECT_NE(e.to_string().find("office.door_width_m"), std::string::npos);
}

TEST(SpareIo, ToolRejectsBadInputWithExitStatus2) {
  const std::string tool = std::string(CENTIBOTS_BIN_DIR) + "/spare_tool";
  if (!fs::exists(tool)) GTEST_SKIP() << "spare_tool not built";
  const auto run = [&](const std::string& args) {
    const int rc = std::system((tool + " " + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  EXPECT_EQ(run("--map /nonexistent.yaml"), 2);
  EXPECT_EQ(run("--map " + std::string(CENTIBOTS_SOURCE_DIR) + "/config/buildings/office.yaml --ooi 1"), 2);
  EXPECT_EQ(run("--map " + std::string(CENTIBOTS_SOURCE_DIR) + "/config/buildings/office.yaml --robots 0"), 2);
  EXPECT_EQ(run("--bogus"), 2);
}

}  // namespace
}  // namespace centibots::spare
