#include <gtest/gtest.h>

#include "centibots/mapping/assignment.hpp"
#include "centibots/mapping/mapper.hpp"

namespace centibots::mapping {
namespace {

Frontier at(double x, double y, int size) {
  Frontier f;
  f.centroid_m = f.goal_m = {x, y};
  f.size = size;
  return f;
}

TEST(Assignment, TwoMappersTakeFrontiersApart) {
  // Two frontiers close together near both robots, one far away. Uncoordinated, both robots
  // would take the nearest; with Burgard's discount the second goes elsewhere.
  const std::vector<Frontier> fs = {at(2.0, 0.0, 10), at(2.5, 0.0, 10), at(12.0, 0.0, 10)};
  const std::vector<std::vector<std::optional<double>>> costs = {{2.0, 2.5, 12.0},
                                                                 {2.1, 2.4, 11.0}};
  const auto a = assign_frontiers(fs, costs, 0.1);
  ASSERT_TRUE(a[0] && a[1]);
  EXPECT_NE(*a[0], *a[1]);
  EXPECT_GT((fs[*a[0]].goal_m - fs[*a[1]].goal_m).norm(), 5.0);
}

TEST(Assignment, UnreachableFrontierIsNeverAssigned) {
  const std::vector<Frontier> fs = {at(1.0, 0.0, 5)};
  const auto a = assign_frontiers(fs, {{std::nullopt}, {1.0}}, 0.1);
  EXPECT_FALSE(a[0]);
  ASSERT_TRUE(a[1]);
  EXPECT_EQ(*a[1], 0);
}

// A corridor along x, 0.2 m cells, open (unknown) at both ends: two mappers near the middle.
OccupancyGrid corridor() {
  OccupancyGrid g(120, 9, 0.2, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int x = 40; x < 80; ++x)
    for (int y = 1; y < 8; ++y) g.set({x, y}, OccupancyGrid::kFree);
  for (int x = 0; x < 40; ++x)
    for (int y = 1; y < 8; ++y) g.set({x, y}, OccupancyGrid::kUnknown);
  for (int x = 80; x < 120; ++x)
    for (int y = 1; y < 8; ++y) g.set({x, y}, OccupancyGrid::kUnknown);
  return g;
}

TEST(MapperBehaviour, ClaimsHeardSendMappersToOppositeEnds) {
  MapperParams p;
  p.planning_resolution_m = 0.2;
  const PlanningView view = build_planning_view(corridor(), p);
  ASSERT_EQ(view.frontiers.size(), 2u);
  // Both start slightly left of the middle: alone, each would go left.
  MapperBehaviour a(1, p), b(2, p);
  const MapperPose pa{11.0, 0.9, 0.0}, pb{11.4, 0.9, 0.0};
  ASSERT_TRUE(a.needs_goal(0.0, pa, true));
  const MapperDecision da = a.decide(view, pa, 0.0, {});
  ASSERT_EQ(da.status, MapperStatus::kExploring);
  ASSERT_TRUE(da.claim);
  EXPECT_LT(da.goal_m.x(), 10.0);
  const MapperDecision alone = MapperBehaviour(3, p).decide(view, pb, 0.0, {});
  EXPECT_LT(alone.goal_m.x(), 10.0);
  const MapperDecision db = b.decide(view, pb, 0.0, {*da.claim});
  ASSERT_EQ(db.status, MapperStatus::kExploring);
  EXPECT_GT(db.goal_m.x(), 14.0);
  EXPECT_FALSE(db.waypoints_m.empty());
  EXPECT_NEAR((db.waypoints_m.back() - db.goal_m).norm(), 0.0, 1e-9);
}

TEST(MapperBehaviour, NoFrontierEndsAndBudgetStops) {
  MapperParams p;
  OccupancyGrid known(30, 30, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int y = 5; y < 25; ++y)
    for (int x = 5; x < 25; ++x) known.set({x, y}, OccupancyGrid::kFree);
  MapperBehaviour m(1, p);
  EXPECT_EQ(m.decide(build_planning_view(known, p), {1.5, 1.5, 0.0}, 0.0, {}).status,
            MapperStatus::kNoFrontier);
  p.time_budget_s = 10.0;
  MapperBehaviour budget(2, p);
  EXPECT_EQ(budget.decide(build_planning_view(corridor(), p), {11.0, 0.9, 0.0}, 11.0, {}).status,
            MapperStatus::kBudgetSpent);
}

TEST(MapperBehaviour, KeyframesAfterMotion) {
  MapperBehaviour m(4, MapperParams{});
  EXPECT_TRUE(m.wants_scan({0, 0, 0}, 0.0));
  const ScanMessage s = m.make_scan({0, 0, 0}, 0.0, -1.0, 0.1, 8.0, {1.0f, 2.5f});
  EXPECT_EQ(s.ranges_mm, (std::vector<std::uint16_t>{1000, 2500}));
  EXPECT_EQ(s.robot, 4u);
  EXPECT_FALSE(m.wants_scan({0.05, 0, 0}, 0.2));
  EXPECT_TRUE(m.wants_scan({0.5, 0, 0}, 0.4));
  EXPECT_TRUE(m.wants_scan({0.0, 0, 1.0}, 0.4));
  EXPECT_EQ(m.make_scan({0.5, 0, 0}, 0.4, -1.0, 0.1, 8.0, {}).sequence, s.sequence + 1);
}

}  // namespace
}  // namespace centibots::mapping
