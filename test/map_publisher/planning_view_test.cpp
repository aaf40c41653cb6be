// Planning on the mapper's view (issue 6, session 6): narrow doors stay open with a soft
// clearance cost instead of a wide hard inflation; goal commitment keeps a frontier across
// re-plans; a robot that makes no progress is caught as stuck even when every re-plan picks
// the same goal; a long frontier is not given up because its near end was reached.
#include <gtest/gtest.h>

#include <stdexcept>

#include "centibots/mapping/mapper.hpp"
#include "test_grids.hpp"
#include "centibots/mapping/planner.hpp"

namespace centibots::mapping {
namespace {

constexpr double kRes = 0.1;

/// Two 3 m x 3 m rooms side by side at 0.1 m / `scale`, split by a 0.1 m wall at x = 3.0 m
/// with a door `door_cells` cells wide in its middle; everything known free except walls.
OccupancyGrid two_rooms(int door_cells, int scale = 1) {
  const int w = 62 * scale, h = 30 * scale;
  OccupancyGrid g(w, h, kRes / scale, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  for (int x = 0; x < w; ++x) {
    g.set({x, 0}, OccupancyGrid::kOccupied);
    g.set({x, h - 1}, OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < h; ++y) {
    g.set({0, y}, OccupancyGrid::kOccupied);
    g.set({w - 1, y}, OccupancyGrid::kOccupied);
    const bool door = y >= h / 2 - door_cells / 2 && y < h / 2 - door_cells / 2 + door_cells;
    for (int x = 30 * scale; x < 31 * scale && !door; ++x) g.set({x, y}, OccupancyGrid::kOccupied);
  }
  return g;
}

TEST(PlanningView, EightyCentimetreDoorStaysOpen) {
  MapperParams p;
  p.planning_resolution_m = kRes;
  const PlanningView view = build_planning_view(two_rooms(8), p);
  const CellIndex left{10, 15}, right{50, 15};
  ASSERT_TRUE(view.inflated.is_free(left));
  EXPECT_TRUE(cost_field(view.inflated, left, 3, std::numeric_limits<float>::infinity(), view.weight)
                  .reachable(view.inflated, right));
  // A 0.4 m gap is no door for a 0.5 m robot.
  const PlanningView shut = build_planning_view(two_rooms(4), p);
  EXPECT_FALSE(cost_field(shut.inflated, left).reachable(shut.inflated, right));
}

TEST(PlanningView, ClearanceIsMeasuredOnTheMapsOwnCells) {
  // The map at 0.05 m, planned on at 0.1 m: two rooms split by a 0.1 m wall with an 0.8 m
  // door, or a 0.4 m gap; the clearance comes from the 0.05 m cells (session 8).
  MapperParams p;
  p.planning_resolution_m = kRes;
  const PlanningView view = build_planning_view(two_rooms(16, 2), p);
  ASSERT_EQ(view.coarse.resolution_m(), kRes);
  ASSERT_EQ(view.clearance_m.size(), view.coarse.cell_count());
  // A free coarse cell next to the wall: its 0.05 m cells lie 0.05 and 0.1 m from it, so its
  // centre 0.075 m (the coarse map's own distance would say 0.1 m).
  EXPECT_NEAR(view.clearance_m[view.coarse.index({29, 5})], 0.075, 1e-6);
  EXPECT_EQ(passable(view, p.robot_radius_m + p.clearance_margin_m).data(), view.inflated.data());
  const CellIndex left{10, 15}, right{50, 15};
  ASSERT_TRUE(view.inflated.is_free(left));
  EXPECT_TRUE(cost_field(view.inflated, left, 3, std::numeric_limits<float>::infinity(), view.weight)
                  .reachable(view.inflated, right));
  const PlanningView shut = build_planning_view(two_rooms(8, 2), p);
  EXPECT_FALSE(cost_field(shut.inflated, left).reachable(shut.inflated, right));
  // Even the body alone (the mapper's last resort) does not fit through 0.4 m.
  const OccupancyGrid body = passable(shut, p.robot_radius_m + 0.5 * kRes);
  EXPECT_FALSE(cost_field(body, left).reachable(body, right));
}

TEST(PlanningView, WeightIsOneInTheOpenAndHigherNearWalls) {
  MapperParams p;
  p.planning_resolution_m = kRes;
  const PlanningView view = build_planning_view(two_rooms(8), p);
  ASSERT_EQ(view.weight.size(), view.coarse.cell_count());
  for (float w : view.weight) {
    EXPECT_GE(w, 1.0f);
    EXPECT_LE(w, 1.0f + static_cast<float>(p.clearance_weight) + 1e-5f);
  }
  const auto w = [&](CellIndex c) { return view.weight[view.coarse.index(c)]; };
  EXPECT_FLOAT_EQ(w({15, 15}), 1.0f);  // room centre, 1.5 m from any wall
  EXPECT_GT(w({5, 15}), w({8, 15}));    // nearer the outer wall costs more
}

TEST(Planner, CellWeightPullsThePathOffAHeavyBand) {
  // Open 2 m x 2 m; a heavy band along y = 1.0 m between start and goal, except a detour
  // lane far out. Unweighted the path goes straight; weighted it avoids the band.
  OccupancyGrid g(20, 20, kRes, Eigen::Vector2d::Zero(), OccupancyGrid::kFree);
  std::vector<float> weight(g.cell_count(), 1.0f);
  for (int x = 3; x < 17; ++x) weight[g.index({x, 10})] = 30.0f;
  const auto heavy = [&](const std::vector<Eigen::Vector2d>& path) {
    int n = 0;
    for (const auto& pt : path) n += weight[g.index(g.cell_at(pt))] > 1.0f;
    return n;
  };
  const auto plain = astar(g, {10, 5}, {10, 15});
  const auto soft = astar(g, {10, 5}, {10, 15}, 3, weight);
  ASSERT_TRUE(plain && soft);
  EXPECT_GT(heavy(*plain), 0);
  EXPECT_EQ(heavy(*soft), 0);
  // The weighted Dijkstra agrees with the weighted A* on the cost of getting there.
  const CostField f = cost_field(g, {10, 5}, 3, std::numeric_limits<float>::infinity(), weight);
  const CostField f_plain = cost_field(g, {10, 5});
  EXPECT_GT(f.at(g, {10, 15}), f_plain.at(g, {10, 15}));
  EXPECT_THROW(astar(g, {10, 5}, {10, 15}, 3, std::vector<float>(7, 1.0f)), std::invalid_argument);
  EXPECT_THROW(cost_field(g, {10, 5}, 3, 1.0f, std::vector<float>(7, 1.0f)), std::invalid_argument);
}

using testing::corridor;

TEST(MapperBehaviour, KeepsItsFrontierAtReplanUnlessAnotherIsMuchBetter) {
  MapperParams p;
  p.planning_resolution_m = kRes;
  const PlanningView view = build_planning_view(corridor(), p);
  ASSERT_EQ(view.frontiers.size(), 2u);
  MapperBehaviour m(1, p);
  // Just left of the middle: the left end is nearer.
  const MapperDecision first = m.decide(view, {4.8, 0.7, 0.0}, 0.0, {});
  ASSERT_EQ(first.status, MapperStatus::kExploring);
  ASSERT_LT(first.goal_m.x(), 5.0);
  // Having drifted a little right of the middle, a fresh mapper would turn right; the
  // committed one keeps going left.
  const MapperPose drifted{5.3, 0.7, 0.0};
  EXPECT_GT(MapperBehaviour(2, p).decide(view, drifted, 6.0, {}).goal_m.x(), 5.0);
  const MapperDecision again = m.decide(view, drifted, 6.0, {});
  ASSERT_EQ(again.status, MapperStatus::kExploring);
  EXPECT_LT(again.goal_m.x(), 5.0);
  // Far to the right, the other end wins in spite of the commitment.
  EXPECT_GT(m.decide(view, {7.5, 0.7, 0.0}, 12.0, {}).goal_m.x(), 5.0);
}

TEST(MapperBehaviour, StuckIsCaughtThoughEveryReplanKeepsTheGoal) {
  MapperParams p;
  p.planning_resolution_m = kRes;
  const PlanningView view = build_planning_view(corridor(), p);
  MapperBehaviour m(1, p);
  const MapperPose wedged{4.0, 0.7, 0.0};
  const MapperDecision d = m.decide(view, wedged, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  const Eigen::Vector2d goal = d.goal_m;
  double t = 0.0;
  bool stuck = false;
  // Re-plan whenever asked; the robot never moves.
  while (t < 4.0 * p.stuck_period_s && !stuck) {
    t += 1.0;
    if (!m.needs_goal(t, wedged, false, &view.coarse)) continue;
    const MapperDecision r = m.decide(view, wedged, t, {});
    ASSERT_EQ(r.status, MapperStatus::kExploring);
    stuck = (r.goal_m - goal).norm() > p.blacklist_radius_m;
  }
  EXPECT_TRUE(stuck) << "the same goal was re-planned for " << t << " s without progress";
}

TEST(MapperBehaviour, LongFrontierIsNotGivenUpAtItsNearEnd) {
  // A room seen through its door: one frontier running 5.8 m along y at x = 5.9 m. The robot
  // reached its near end; its far end is still worth a visit.
  MapperParams p;
  p.planning_resolution_m = kRes;
  OccupancyGrid g(80, 60, kRes, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int x = 1; x < 79; ++x)
    for (int y = 1; y < 59; ++y) g.set({x, y}, x < 60 ? OccupancyGrid::kFree : OccupancyGrid::kUnknown);
  const PlanningView view = build_planning_view(g, p);
  ASSERT_EQ(view.frontiers.size(), 1u);
  MapperBehaviour m(1, p);
  const MapperPose start{5.5, 0.6, 0.0};
  const MapperDecision d = m.decide(view, start, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  ASSERT_TRUE(m.needs_goal(1.0, {d.goal_m.x(), d.goal_m.y(), 0.0}, true, &view.coarse));
  const MapperDecision next = m.decide(view, {d.goal_m.x(), d.goal_m.y(), 0.0}, 1.0, {});
  ASSERT_EQ(next.status, MapperStatus::kExploring);
  EXPECT_GE((next.goal_m - d.goal_m).norm(), p.blacklist_radius_m);
  EXPECT_NEAR(next.goal_m.x(), d.goal_m.x(), 0.5);  // the same frontier, further along
}

}  // namespace
}  // namespace centibots::mapping
