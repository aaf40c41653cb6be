// A frontier the clearance keeps the robot from, but that it gets near squeezing by on its
// bare body radius (MapperParams::squeeze_reach_m, issue 6, session 9). Before, such a
// frontier (the apex of an acute corner of walls on ipa_office_a) was a goal only once no
// other frontier was reachable, and with 6 mappers it cost one of them a 40 m trip back
// across the building at the end of the run; now the robot near it takes it.
#include <gtest/gtest.h>

#include "centibots/mapping/mapper.hpp"

namespace centibots::mapping {
namespace {

void fill(OccupancyGrid& g, int x0, int x1, int y0, int y1, std::int8_t v) {
  for (int x = x0; x < x1; ++x)
    for (int y = y0; y < y1; ++y) g.set({x, y}, v);
}

/// At 0.05 m (planned on at 0.1 m): a 4 x 3 m room (x, y from 0.2 m) and, off its east
/// wall, a corridor 1.2 m wide to x = 18 m that ends in unknown. In the room's north wall a
/// slot 0.65 m wide and 0.4 m deep (x 2.05-2.7 m, y 3.2-3.6 m) that ends in unknown: on the
/// planning grid its middle cells lie 0.325 m from the walls, under the 0.35 m the body
/// keeps with its clearance and over the 0.3 m it needs squeezing by.
OccupancyGrid room_with_slot() {
  OccupancyGrid g(400, 120, 0.05, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  fill(g, 4, 84, 4, 64, OccupancyGrid::kFree);
  fill(g, 84, 360, 24, 48, OccupancyGrid::kFree);
  fill(g, 360, 380, 24, 48, OccupancyGrid::kUnknown);
  fill(g, 41, 54, 64, 72, OccupancyGrid::kFree);
  fill(g, 41, 54, 72, 82, OccupancyGrid::kUnknown);
  return g;
}

struct Slot : ::testing::Test {
  MapperParams p;
  PlanningView view = build_planning_view(room_with_slot(), p);
  const MapperPose below_the_slot{2.35, 2.5, 0.0};
};

TEST_F(Slot, TheRobotNearItSqueezesToTheFrontierFirst) {
  ASSERT_EQ(view.frontiers.size(), 2u);
  const Eigen::Vector2d in_slot(2.35, 3.45);
  ASSERT_TRUE(view.inflated.is_occupied(view.inflated.cell_at(in_slot)));
  ASSERT_TRUE(view.squeezed.is_free(view.squeezed.cell_at(in_slot)));
  MapperBehaviour m(1, p);
  const MapperDecision d = m.decide(view, below_the_slot, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  EXPECT_NEAR(d.goal_m.x(), 2.35, 0.15);
  EXPECT_GT(d.goal_m.y(), 3.2);  // in the slot
  ASSERT_FALSE(d.waypoints_m.empty());
  EXPECT_GT(d.waypoints_m.back().y(), 3.2);
}

TEST_F(Slot, WithoutASqueezeReachItWaitsUntilNothingElseIsLeft) {
  p.squeeze_reach_m = 0.0;
  MapperBehaviour m(1, p);
  const MapperDecision d = m.decide(view, below_the_slot, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  EXPECT_GT(d.goal_m.x(), 17.0);  // the corridor's end first
}

TEST_F(Slot, ARobotFarFromItLeavesItForLater) {
  // 10 m down the corridor, the squeezing path costs more than a squeeze_reach_m of 5 m:
  // the slot is no goal for it while the corridor's end is.
  p.squeeze_reach_m = 5.0;
  MapperBehaviour m(1, p);
  const MapperDecision d = m.decide(view, {12.0, 1.8, 0.0}, 0.0, {});
  ASSERT_EQ(d.status, MapperStatus::kExploring);
  EXPECT_GT(d.goal_m.x(), 17.0);
  // With the corridor's end gone (its frontier resolved), the slot is what is left: the
  // robot goes there, squeezing, however far (mapping ends only with no frontier left).
  OccupancyGrid g = room_with_slot();
  fill(g, 360, 380, 24, 48, OccupancyGrid::kFree);
  fill(g, 380, 381, 24, 48, OccupancyGrid::kOccupied);
  const PlanningView only_slot = build_planning_view(g, p);
  ASSERT_EQ(only_slot.frontiers.size(), 1u);
  MapperBehaviour n(2, p);
  const MapperDecision e = n.decide(only_slot, {12.0, 1.8, 0.0}, 0.0, {});
  ASSERT_EQ(e.status, MapperStatus::kExploring);
  EXPECT_NEAR(e.goal_m.x(), 2.35, 0.15);
}

}  // namespace
}  // namespace centibots::mapping
