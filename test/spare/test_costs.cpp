// Each cost function's value on small hand-built graphs, and the incremental deltas
// against full recomputation.
#include <gtest/gtest.h>

#include <limits>

#include "centibots/spare/annealer.hpp"
#include "centibots/spare/costs.hpp"
#include "centibots/spare/spare_config.hpp"
#include "centibots/common/rng.hpp"

namespace centibots::spare {
namespace {

// A path 0-1-2-3-4 of 1 m edges plus a spur 2-5 (2 m); 0, 1 corridor, the rest room.
TopoGraph line_graph() {
  TopoGraph g;
  for (int i = 0; i < 6; ++i) {
    TgVertex v;
    v.position_m = i < 5 ? Eigen::Vector2d(i, 0) : Eigen::Vector2d(2, 2);
    v.type = i < 2 ? AreaType::kCorridor : AreaType::kRoom;
    g.add_vertex(v);
  }
  for (const auto& [a, b, len] : {std::tuple{0, 1, 1.0}, {1, 2, 1.0}, {2, 3, 1.0}, {3, 4, 1.0}, {2, 5, 2.0}}) {
    TgEdge e;
    e.a = a;
    e.b = b;
    e.length_m = len;
    g.add_edge(e);
  }
  return g;
}

CostWeights only(int i) {
  CostWeights w{};
  w[static_cast<std::size_t>(i - 1)] = 1.0;
  return w;
}

std::vector<std::uint8_t> alloc_of(std::initializer_list<int> on, int n = 6) {
  std::vector<std::uint8_t> a(static_cast<std::size_t>(n), 0);
  for (const int v : on) a[static_cast<std::size_t>(v)] = 1;
  return a;
}

struct Costs : ::testing::Test {
  TopoGraph g = line_graph();
  GraphFacts f{g};
  CostParams p = [] {
    CostParams q;
    q.sensor_range_m = 2.0;
    q.c5_intervals = {{-0.6, 5.0}, {0.0, -1.0}, {0.5, 2.0}};  // d<0.8: 5, d<=2: -1, d<=3: 2
    q.c5_far_cost = 7.0;
    q.c5_uncovered_cost = 0.0;
    q.ooi_threshold_m = 1.5;
    q.desired_robots = 2;
    return q;
  }();
  double cost(int i, std::initializer_list<int> on, MissionFacts mf = {}) {
    return CostModel(g, f, only(i), p, mf).total(alloc_of(on));
  }
};

TEST_F(Costs, CorridorAndOfficeOccupancy) {
  EXPECT_EQ(cost(1, {0}), -1.0);  // c1: corridor vertex
  EXPECT_EQ(cost(1, {3}), 1.0);
  EXPECT_EQ(cost(1, {0, 3}), 0.0);
  EXPECT_EQ(cost(2, {3}), -1.0);  // c2: room vertex
  EXPECT_EQ(cost(2, {0}), 1.0);
  EXPECT_EQ(cost(3, {0, 1}), -2.0);  // c3, c4: the paper's rules as printed
  EXPECT_EQ(cost(4, {0, 1}), 2.0);
  EXPECT_EQ(cost(1, {}), 0.0);  // deallocated vertices cost nothing
}

TEST_F(Costs, SensorCoverageIntervals) {
  EXPECT_EQ(cost(5, {0}), 7.0);          // alone: the far value
  EXPECT_EQ(cost(5, {0, 1}), -2.0);      // d = 1: (d - R) / R = -0.5 -> -1 each
  EXPECT_EQ(cost(5, {0, 4}), 7.0 * 2);   // d = 4: beyond the last interval
  EXPECT_EQ(cost(5, {0, 3}), 2.0 * 2);   // d = 3: (3 - 2) / 2 = 0.5 -> 2 each
  EXPECT_EQ(cost(5, {0, 1, 2}), -3.0);   // nearest is 1 m for everyone
  EXPECT_EQ(cost(5, {3, 5}), 2.0 * 2);   // 3-2-5 is 3 m along the graph
}

TEST_F(Costs, UncoveredVerticesCostTheirDeallocateValue) {
  p.c5_uncovered_cost = 4.0;
  std::vector<std::vector<int>> sees = {{1}, {0, 2}, {1, 3, 5}, {2, 4}, {3}, {2}};
  MissionFacts mf;
  mf.sees = &sees;
  const CostModel m(g, f, only(5), p, mf);
  EXPECT_EQ(m.total(alloc_of({2})), 7.0 + 4.0 * 2);  // 0 and 4 unseen
  EXPECT_EQ(m.total(alloc_of({})), 4.0 * 6);
}

TEST_F(Costs, BackboneOoiVisibilityArticulation) {
  MissionFacts mf;
  mf.backbone = {0, 1, 1, 1, 0, 0};
  EXPECT_EQ(cost(6, {1, 4}, mf), -1.0 + 1.0);  // c6
  mf.ooi_vertex = 4;
  EXPECT_EQ(cost(7, {3}, mf), -1.0);  // 1 m from the OOI
  EXPECT_EQ(cost(7, {1}, mf), 1.0);   // 3 m > 1.5 m
  EXPECT_EQ(cost(8, {2}), 0.0);       // c8 = N_Emax - N_E: vertex 2 has the max degree 3
  EXPECT_EQ(cost(8, {0, 4}), 4.0);
  EXPECT_EQ(cost(9, {2}), 0.0);       // c9: 2 is an articulation point
  EXPECT_EQ(cost(9, {0}), 1.0);
}

TEST_F(Costs, RobotCount) {
  EXPECT_EQ(cost(10, {}), 2.0);  // |N* - N_R|
  EXPECT_EQ(cost(10, {0, 1}), 0.0);
  EXPECT_EQ(cost(10, {0, 1, 2, 3}), 2.0);
}

// Coverage (issue 3: search placements must see the floor): with the search preset and the
// default parameters, a dead-end room that only its own vertex sees is worth a robot even
// when N_R* is already placed, so no placement leaves it unsearched. The room's vertex is
// beyond R from the others, so c5's spacing intervals are neutral and the trade is the
// unseen vertex against c10 and c8 alone.
TEST(CostsDefaults, SearchSendsARobotToAnUnseenDeadEndRoomBeyondTheCount) {
  TopoGraph g;  // a corridor 0-1-2 and a room 3 off vertex 1, 6 m away
  for (int i = 0; i < 4; ++i) {
    TgVertex v;
    v.position_m = i < 3 ? Eigen::Vector2d(2.0 * i, 0) : Eigen::Vector2d(2, 6);
    v.type = i < 3 ? AreaType::kCorridor : AreaType::kRoom;
    g.add_vertex(v);
  }
  for (const auto& [a, b, len] : {std::tuple{0, 1, 2.0}, {1, 2, 2.0}, {1, 3, 6.0}}) {
    TgEdge e;
    e.a = a;
    e.b = b;
    e.length_m = len;
    g.add_edge(e);
  }
  const GraphFacts facts(g);
  CostParams p;  // the defaults: R = 5 m
  p.desired_robots = 1;
  const std::vector<std::vector<int>> sees = {{1, 2}, {0, 2}, {0, 1}, {}};  // the room is seen by none
  MissionFacts mf;
  mf.sees = &sees;
  const CostModel m(g, facts, kSearchWeights, p, mf);
  Allocation a(m, alloc_of({1}, 4));  // N_R* reached; the corridor seen, the room not
  EXPECT_LT(a.delta_toggle(3), 0.0);
  EXPECT_EQ(greedy_baseline(m).alloc[3], 1);
  EXPECT_EQ(anneal(m, AnnealOptions{}, 1)->alloc[3], 1);
}

// The incremental deltas subtract c5's costs from each other (costs.cpp); an infinite cost
// would make that NaN, so validation names it instead.
TEST(CostsConfig, NonFiniteC5CostsAreRejected) {
  CostParams p;
  ConfigErrors ok;
  validate(p, "costs", ok);
  EXPECT_TRUE(ok.empty()) << ok.to_string();
  p.c5_intervals[1].cost = std::numeric_limits<double>::infinity();
  p.c5_far_cost = std::numeric_limits<double>::quiet_NaN();
  p.c5_uncovered_cost = -std::numeric_limits<double>::infinity();
  ConfigErrors e;
  validate(p, "costs", e);
  for (const char* k : {"costs.c5_intervals[1].cost", "costs.c5_far_cost", "costs.c5_uncovered_cost"}) {
    EXPECT_NE(e.to_string().find(k), std::string::npos) << k << " in " << e.to_string();
  }
}

// Allocation tracks c5 by level (costs.hpp): the level of a distance must be the interval
// c5_of picks, and the far level past the last bound.
TEST_F(Costs, C5LevelsAreTheIntervalsC5Picks) {
  const CostModel m(g, f, only(5), p, {});
  ASSERT_EQ(m.c5_levels(), static_cast<int>(p.c5_intervals.size()));
  for (int i = 0; i <= 500; ++i) {
    const double d = 0.01 * i;
    const int level = m.c5_level(d);
    ASSERT_GE(level, 0);
    ASSERT_LE(level, m.c5_levels());
    const double expected = level < m.c5_levels() ? p.c5_intervals[static_cast<std::size_t>(level)].cost : p.c5_far_cost;
    EXPECT_EQ(m.c5_of(d), expected) << "d = " << d;
  }
  EXPECT_EQ(m.c5_level(std::numeric_limits<double>::infinity()), m.c5_levels());
}

// A level per interval, a bit per level: the most intervals validation allows and a single
// one must give exact deltas (toggle, delta_toggle, delta_relocate) through a random walk.
TEST_F(Costs, IncrementalDeltasAreExactForAnyNumberOfIntervals) {
  for (const int intervals : {1, 2, kMaxC5Levels}) {
    p.c5_intervals.clear();
    for (int j = 0; j < intervals; ++j) {
      // bounds from -0.95 up to 1.0 ((d - R) / R for d up to 4 m with R = 2 m), costs all different
      const double bound = intervals == 1 ? 0.0 : -0.95 + 1.95 * j / (intervals - 1);
      p.c5_intervals.push_back({bound, static_cast<double>((j * 7) % 11) - 5.0});
    }
    p.c5_far_cost = 3.0;
    p.c5_uncovered_cost = 2.0;
    ConfigErrors errors;
    validate(p, "costs", errors);
    ASSERT_TRUE(errors.empty()) << errors.to_string();
    std::vector<std::vector<int>> sees = {{1}, {0, 2}, {1, 3, 5}, {2, 4}, {3}, {2}};
    MissionFacts mf;
    mf.sees = &sees;
    const CostModel m(g, f, {0, 0, 0, 0, 3, 0, 0, 1, 0, 2}, p, mf);
    Allocation a(m, alloc_of({0, 2}));
    Rng rng = make_rng(static_cast<std::uint64_t>(intervals), "levels");
    for (int i = 0; i < 400; ++i) {
      const int v = static_cast<int>(rng() % 6);
      std::vector<std::uint8_t> alt = a.flags();
      alt[static_cast<std::size_t>(v)] ^= 1;
      const double full = m.total(alt) - m.total(a.flags());
      EXPECT_NEAR(a.delta_toggle(v), full, 1e-9) << intervals << " intervals, vertex " << v;
      const int u = static_cast<int>(rng() % 6);
      if (a.allocated(u) && !a.allocated(v)) {
        std::vector<std::uint8_t> moved = a.flags();
        moved[static_cast<std::size_t>(u)] = 0;
        moved[static_cast<std::size_t>(v)] = 1;
        EXPECT_NEAR(a.delta_relocate(u, v), m.total(moved) - m.total(a.flags()), 1e-9) << intervals << ": " << u << " -> " << v;
      }
      EXPECT_NEAR(a.toggle(v), full, 1e-9);
      EXPECT_NEAR(a.cost(), m.total(a.flags()), 1e-9);
    }
  }
}

// The toggle's walk pairs each c5 neighbour of a vertex with a vertex it sees (one loop) and
// pads the shorter list with entries on a spare slot: exact deltas when a vertex sees far
// beyond c5's horizon (0, 5), sees nothing (4), or both lists are empty on a lone vertex.
TEST_F(Costs, IncrementalDeltasAreExactWhateverTheListLengths) {
  p.c5_intervals = {{-0.5, 3.0}, {0.0, -1.0}};  // horizon d <= R = 2 m
  p.c5_far_cost = 1.0;
  p.c5_uncovered_cost = 2.0;
  std::vector<std::vector<int>> sees = {{1, 2, 3, 4, 5}, {0}, {1, 3}, {2}, {}, {0, 1, 2, 3, 4}};
  MissionFacts mf;
  mf.sees = &sees;
  const CostModel m(g, f, {0, 0, 0, 0, 3, 0, 0, 1, 0, 2}, p, mf);
  Allocation a(m, alloc_of({0, 4}));
  Rng rng = make_rng(7, "padded walk");
  for (int i = 0; i < 400; ++i) {
    const int v = static_cast<int>(rng() % 6);
    std::vector<std::uint8_t> alt = a.flags();
    alt[static_cast<std::size_t>(v)] ^= 1;
    const double full = m.total(alt) - m.total(a.flags());
    EXPECT_NEAR(a.delta_toggle(v), full, 1e-9) << "vertex " << v;
    EXPECT_NEAR(a.toggle(v), full, 1e-9) << "vertex " << v;
    EXPECT_NEAR(a.cost(), m.total(a.flags()), 1e-9);
  }
}

// A bit per level and one for "allocated" in a 32-bit word: more intervals are a
// configuration error naming the key.
TEST(CostsConfig, TooManyC5IntervalsAreRejected) {
  CostParams p;
  p.c5_intervals.clear();
  for (int j = 0; j <= kMaxC5Levels; ++j) p.c5_intervals.push_back({-0.9 + 0.01 * j, 1.0});
  ConfigErrors e;
  validate(p, "costs", e);
  EXPECT_NE(e.to_string().find("costs.c5_intervals"), std::string::npos) << e.to_string();
}

TEST_F(Costs, IncrementalDeltasMatchFullRecomputation) {
  p.c5_uncovered_cost = 3.0;
  std::vector<std::vector<int>> sees = {{1}, {0, 2}, {1, 3, 5}, {2, 4}, {3}, {2}};
  MissionFacts mf;
  mf.sees = &sees;
  mf.backbone = {1, 1, 0, 0, 0, 1};
  mf.ooi_vertex = 5;
  const CostWeights w = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const CostModel m(g, f, w, p, mf);
  Allocation a(m, alloc_of({1, 4}));
  EXPECT_NEAR(a.cost(), m.total(a.flags()), 1e-9);
  Rng rng = make_rng(3, "test");
  for (int i = 0; i < 500; ++i) {
    const int v = static_cast<int>(rng() % 6);
    const double predicted = a.delta_toggle(v);
    const double before = a.cost();
    const double applied = a.toggle(v);
    EXPECT_NEAR(predicted, applied, 1e-9);
    EXPECT_NEAR(a.cost(), before + applied, 1e-9);
    EXPECT_NEAR(a.cost(), m.total(a.flags()), 1e-6);
  }
}

TEST_F(Costs, RelocationDeltaMatchesFullRecomputation) {
  p.c5_uncovered_cost = 3.0;
  std::vector<std::vector<int>> sees = {{1}, {0, 2}, {1, 3, 5}, {2, 4}, {3}, {2}};
  MissionFacts mf;
  mf.sees = &sees;
  mf.backbone = {1, 0, 0, 1, 0, 1};
  mf.ooi_vertex = 2;
  const CostWeights w = {3, 1, 0, 2, 7, 5, 4, 2, 6, 30};
  const CostModel m(g, f, w, p, mf);
  Allocation a(m, alloc_of({0, 3}));
  Rng rng = make_rng(5, "test");
  int checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const int u = static_cast<int>(rng() % 6);
    const int v = static_cast<int>(rng() % 6);
    if (!a.allocated(u) || a.allocated(v)) {
      a.toggle(static_cast<int>(rng() % 6));  // wander through allocations of every size
      continue;
    }
    const std::vector<std::uint8_t> before = a.flags();
    std::vector<std::uint8_t> after = before;
    after[static_cast<std::size_t>(u)] = 0;
    after[static_cast<std::size_t>(v)] = 1;
    EXPECT_NEAR(a.delta_relocate(u, v), m.total(after) - m.total(before), 1e-6) << u << " -> " << v;
    EXPECT_EQ(a.flags(), before);  // evaluating changes nothing
    ++checked;
    if (rng() % 2 == 0) {
      a.toggle(u);
      a.toggle(v);
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace centibots::spare
