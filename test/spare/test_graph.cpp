// TG invariants: vertices free with clearance >= robot radius, all pairs reachable, path
// lengths consistent with the skeleton; graph facts on hand-built graphs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "centibots/common/map_io.hpp"
#include "centibots/spare/planner.hpp"
#include "centibots/spare/tg_builder.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {

void expect_tg_invariants(const OccupancyGrid& g, const TgOptions& o) {
  auto built = build_topo_graph(g, o);
  ASSERT_TRUE(built) << built.error().message;
  const TopoGraph& tg = built->graph;
  ASSERT_GT(tg.vertex_count(), 1);
  for (const TgVertex& v : tg.vertices()) {
    EXPECT_TRUE(g.is_free(v.cell));
    EXPECT_TRUE(g.is_free(g.cell_at(v.position_m)));
    EXPECT_GE(v.clearance_m, o.robot_radius_m);
  }
  const GraphFacts f(tg);
  EXPECT_TRUE(f.connected());
  const double slack = 2.0 * built->work_grid.resolution_m();
  for (const TgEdge& e : tg.edges()) {
    // An edge follows the skeleton: never shorter than the straight line, and its cells
    // are skeleton cells in free space.
    EXPECT_GE(e.length_m + slack, (tg.vertex(e.a).position_m - tg.vertex(e.b).position_m).norm());
    EXPECT_GE(e.min_clearance_m, o.robot_radius_m - 1e-6);
    for (const CellIndex& c : e.cells) EXPECT_TRUE(g.is_free(c));
    // Spacing of the added vertices (paper, fig. 7): no skeleton edge much longer than the
    // spacing; completeness links are straight and at most 2 R.
    const bool link = tg.vertex(e.a).kind == VertexKind::kCoverage || tg.vertex(e.b).kind == VertexKind::kCoverage;
    EXPECT_LE(e.length_m, (link ? 2.0 * o.sensor_range_m : o.extra_vertex_spacing_ratio * o.sensor_range_m) + slack);
  }
  const int n = tg.vertex_count();
  for (int a = 0; a < n; a += 3) {
    for (int b = 0; b < n; b += 5) {
      const double d = f.distance_m(a, b);
      ASSERT_TRUE(std::isfinite(d));
      EXPECT_NEAR(d, f.distance_m(b, a), 1e-3);
      EXPECT_GE(d + slack, (tg.vertex(a).position_m - tg.vertex(b).position_m).norm());
      // The path's edges add up to the distance.
      const std::vector<int> p = f.path(a, b);
      ASSERT_FALSE(p.empty());
      EXPECT_EQ(p.front(), a);
      EXPECT_EQ(p.back(), b);
      double sum = 0.0;
      for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (const int e : tg.incident(p[i])) {
          const TgEdge& te = tg.edge(e);
          if ((te.a == p[i] && te.b == p[i + 1]) || (te.b == p[i] && te.a == p[i + 1])) best = std::min(best, te.length_m);
        }
        ASSERT_TRUE(std::isfinite(best));
        sum += best;
      }
      EXPECT_NEAR(sum, d, 1e-3);
    }
  }
}

TEST(TopoGraph, InvariantsOnTwoRooms) { expect_tg_invariants(test::two_rooms(), TgOptions{}); }

TEST(TopoGraph, InvariantsOnGeneratedOffices) {
  for (std::uint64_t seed : {1U, 5U}) {
    SCOPED_TRACE(seed);
    TgOptions o;
    o.robot_radius_m = seed == 1 ? 0.2 : 0.3;
    expect_tg_invariants(test::office(seed), o);
  }
}

TEST(TopoGraph, InvariantsOnSharedMap) {
  const std::string path = std::string(CENTIBOTS_SOURCE_DIR) + "/../shared/maps/ipa_office_d.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared maps not present";
  auto g = load_map_server(path);
  ASSERT_TRUE(g);
  expect_tg_invariants(*g, TgOptions{});  // 0.05 m map, coarsened to 0.1 m internally
}

TEST(TopoGraph, CompletenessAddsVerticesInWideHalls) {
  // A 20 m x 20 m hall: its corners are more than R = 5 m from the skeleton's middle.
  auto built = build_topo_graph(test::box(20.0, 20.0), TgOptions{});
  ASSERT_TRUE(built);
  EXPECT_GT(built->coverage_vertices, 0);
  EXPECT_LE(built->unseen_fraction, TgOptions{}.max_unseen_fraction + 1e-9);
}

TEST(TopoGraph, CorridorsAndRoomsBothFound) {
  auto built = build_topo_graph(test::office(2, 40.0, 24.0), TgOptions{});
  ASSERT_TRUE(built);
  int corridor = 0;
  for (const TgEdge& e : built->graph.edges()) corridor += e.type == AreaType::kCorridor ? 1 : 0;
  EXPECT_GT(corridor, 0);
  EXPECT_LT(corridor, built->graph.edge_count());
}

TEST(TopoGraph, StartOutsideFreeSpaceIsAnError) {
  auto built = build_topo_graph(test::two_rooms(), TgOptions{}, Eigen::Vector2d(-5.0, -5.0));
  ASSERT_FALSE(built);
  EXPECT_EQ(built.error().kind, SpareError::Kind::kStartNotFree);
}

TEST(TopoGraph, RobotTooWideIsAnError) {
  TgOptions o;
  o.robot_radius_m = 5.0;
  auto built = build_topo_graph(test::two_rooms(), o);
  ASSERT_FALSE(built);
  EXPECT_EQ(built.error().kind, SpareError::Kind::kNoFreeSpace);
}

TEST(TopoGraph, OnlyTheReachablePartIsKept) {
  OccupancyGrid g = test::two_rooms();
  test::fill(g, 7.9, 3.5, 8.3, 4.5, OccupancyGrid::kOccupied);  // close the door
  auto left = build_topo_graph(g, TgOptions{}, Eigen::Vector2d(2.0, 2.0));
  ASSERT_TRUE(left);
  for (const TgVertex& v : left->graph.vertices()) EXPECT_LT(v.position_m.x(), 8.0);
}

TEST(TopoGraph, CancelStopsTheBuild) {
  auto built = build_topo_graph(test::two_rooms(), TgOptions{}, std::nullopt, [] { return true; });
  ASSERT_FALSE(built);
  EXPECT_EQ(built.error().kind, SpareError::Kind::kCancelled);
}

// A hand-built graph: a square 0-1-2-3 with a tail 3-4-5.
TopoGraph square_with_tail() {
  TopoGraph g;
  const Eigen::Vector2d pos[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}, {0, 3}};
  for (const auto& p : pos) {
    TgVertex v;
    v.position_m = p;
    g.add_vertex(v);
  }
  for (const auto& [a, b] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}, {3, 4}, {4, 5}}) {
    TgEdge e;
    e.a = a;
    e.b = b;
    e.length_m = 1.0;
    g.add_edge(e);
  }
  return g;
}

TEST(GraphFacts, ShortestPathsArticulationPointsDegree) {
  const TopoGraph g = square_with_tail();
  const GraphFacts f(g);
  EXPECT_DOUBLE_EQ(f.distance_m(1, 5), 4.0);
  EXPECT_DOUBLE_EQ(f.distance_m(0, 2), 2.0);
  EXPECT_EQ(f.path(5, 0), (std::vector<int>{5, 4, 3, 0}));
  EXPECT_TRUE(f.is_articulation(3));
  EXPECT_TRUE(f.is_articulation(4));
  EXPECT_FALSE(f.is_articulation(0));
  EXPECT_EQ(f.articulation_count(), 2);
  EXPECT_EQ(f.max_degree(), 3);
  EXPECT_EQ(backbone(f, 5, 1).size(), 5U);  // 5-4-3-0-1 or 5-4-3-2-1, both 4 m
  EXPECT_EQ(backbone(f, 5, 1).front(), 5);
  EXPECT_EQ(backbone(f, 5, 1).back(), 1);
  EXPECT_EQ(g.nearest_vertex({0.9, 1.2}), 2);
}

}  // namespace
}  // namespace centibots::spare
