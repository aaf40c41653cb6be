// The way home of a mapper whose budget is spent (mapping::HomeTrail, plan_home; issue 6,
// session 10): with 100 robots (seed 7, 2026-12-21) two mappers found no path home on their
// own maps — the explorers parked in the start room were walls there — and turned in place
// until the map was final.
#include <gtest/gtest.h>

#include <cmath>

#include "centibots/mapping/home_trail.hpp"
#include "centibots/mapping/planner.hpp"

namespace centibots::mapping {
namespace {

void fill(OccupancyGrid& g, int x0, int x1, int y0, int y1, std::int8_t v) {
  for (int x = x0; x < x1; ++x)
    for (int y = y0; y < y1; ++y) g.set({x, y}, v);
}

/// A disc of occupied cells (a parked robot's body as the lasers saw it).
void body(OccupancyGrid& g, const Eigen::Vector2d& c_m, double r_m) {
  const CellIndex c = g.cell_at(c_m);
  const int r = static_cast<int>(std::ceil(r_m / g.resolution_m()));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if ((g.cell_center({c.x + dx, c.y + dy}) - c_m).norm() <= r_m) g.set({c.x + dx, c.y + dy}, OccupancyGrid::kOccupied);
}

/// At 0.1 m: a 4 x 4 m start room (x, y 0.2-4.2 m) and, off its east wall, a corridor
/// 1.2 m wide (y 1.6-2.8 m) to x = 16 m. Everything is seen: no unknown.
OccupancyGrid room_and_corridor() {
  OccupancyGrid g(170, 45, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  fill(g, 2, 42, 2, 42, OccupancyGrid::kFree);
  fill(g, 42, 160, 16, 28, OccupancyGrid::kFree);
  return g;
}

const Eigen::Vector2d kHome(1.0, 2.2);
const Eigen::Vector2d kOut(15.0, 2.2);

/// The robot drove from home along the corridor's middle to its end, 5 cm a step.
HomeTrail drive_out() {
  HomeTrail t;
  for (double x = kHome.x(); x <= kOut.x() + 1e-9; x += 0.05) t.record({x, kHome.y()});
  return t;
}

TEST(HomeTrail, KeepsThinnedPosesFromHomeAndGivesThemBackReversed) {
  const HomeTrail t = drive_out();
  const auto& pts = t.points();
  ASSERT_GE(pts.size(), 2u);
  EXPECT_EQ(pts.front(), kHome);
  // 14 m at one pose per 0.5 m (0.55 m where rounding skips a step), not one per 5 cm step
  EXPECT_GE(pts.size(), 24u);
  EXPECT_LE(pts.size(), 29u);
  for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_GE((pts[i] - pts[i - 1]).norm(), 0.5 - 1e-9);
  EXPECT_LT((pts.back() - kOut).norm(), 0.5);
  const auto back = t.way_back();
  ASSERT_EQ(back.size(), pts.size());
  EXPECT_EQ(back.front(), pts.back());
  EXPECT_EQ(back.back(), kHome);
  for (std::size_t i = 1; i < back.size(); ++i) EXPECT_LT(back[i].x(), back[i - 1].x());
}

TEST(HomeTrail, CutsALoopWhenTheRobotComesBackNearAnEarlierPose) {
  HomeTrail t;
  for (double x = 0.0; x <= 5.0 + 1e-9; x += 0.05) t.record({x, 0.0});  // out along x
  for (double y = 0.0; y <= 3.0 + 1e-9; y += 0.05) t.record({5.0, y});  // up
  for (double x = 5.0; x >= 2.0 - 1e-9; x -= 0.05) t.record({x, 3.0});  // back west
  for (double y = 3.0; y >= 0.0 - 1e-9; y -= 0.05) t.record({2.0, y});  // down onto the way out
  EXPECT_GE(t.loops_cut(), 1u);
  // Only the way out to x = 2 m is left: the loop round it is not needed to get home.
  for (const auto& p : t.points()) EXPECT_LE(p.x(), 2.4);
  EXPECT_EQ(t.way_back().back(), Eigen::Vector2d(0.0, 0.0));
}

TEST(HomeTrail, IgnoresAPoseThatIsNotFinite) {
  HomeTrail t;
  t.record({std::nan(""), 0.0});
  EXPECT_TRUE(t.empty());
  EXPECT_THROW(HomeTrail(HomeTrailParams{0.0, 0.4}), std::invalid_argument);
}

struct PlanHome : ::testing::Test {
  MapperParams p;
  HomeTrail trail = drive_out();
};

TEST_F(PlanHome, PlansStraightHomeWhenTheMapAllowsIt) {
  const PlanningView view = build_planning_view(room_and_corridor(), p);
  const HomePlan plan = plan_home(view, kOut, kHome, trail);
  ASSERT_EQ(plan.route, HomeRoute::kPlanned);
  EXPECT_EQ(plan.goal_m, kHome);
  ASSERT_FALSE(plan.path_m.empty());
  EXPECT_LT((plan.path_m.back() - kHome).norm(), 0.1);
}

TEST_F(PlanHome, HomeAmongParkedRobotsIsReplacedByTheNearestReachableFreeCell) {
  OccupancyGrid g = room_and_corridor();
  // parked robots round home, 0.4-0.5 m from it: home lies inside their inflation
  body(g, kHome + Eigen::Vector2d(0.45, 0.0), 0.2);
  body(g, kHome + Eigen::Vector2d(-0.45, 0.0), 0.2);
  body(g, kHome + Eigen::Vector2d(0.0, 0.45), 0.2);
  body(g, kHome + Eigen::Vector2d(0.0, -0.45), 0.2);
  const PlanningView view = build_planning_view(g, p);
  ASSERT_FALSE(view.inflated.is_free(view.inflated.cell_at(kHome)));
  ASSERT_FALSE(view.squeezed.is_free(view.squeezed.cell_at(kHome)));
  ASSERT_FALSE(astar(view.squeezed, view.squeezed.cell_at(kOut), view.squeezed.cell_at(kHome), 5));  // as before

  const HomePlan plan = plan_home(view, kOut, kHome, trail);
  ASSERT_EQ(plan.route, HomeRoute::kPlanned);
  EXPECT_NE(plan.goal_m, kHome);
  EXPECT_LE((plan.goal_m - kHome).norm(), 1.5);
  EXPECT_TRUE(view.inflated.is_free(view.inflated.cell_at(plan.goal_m)));
  EXPECT_LT((plan.path_m.back() - plan.goal_m).norm(), 0.1);
}

TEST_F(PlanHome, AWayCutOnTheOwnMapIsDrivenBackAlongTheTrail) {
  OccupancyGrid g = room_and_corridor();
  // phantom walls across the corridor the robot came through: bodies of robots since gone
  fill(g, 80, 82, 16, 28, OccupancyGrid::kOccupied);
  const PlanningView view = build_planning_view(g, p);
  ASSERT_FALSE(astar(view.inflated, view.inflated.cell_at(kOut), view.inflated.cell_at(kHome), 5));
  ASSERT_FALSE(astar(view.squeezed, view.squeezed.cell_at(kOut), view.squeezed.cell_at(kHome), 5));

  const HomePlan plan = plan_home(view, kOut, kHome, trail);
  ASSERT_EQ(plan.route, HomeRoute::kTrailJoined);
  // joined where the trail is nearest home on the robot's side of the cut
  EXPECT_GT(plan.joined_at_m.x(), 8.1);
  EXPECT_LT(plan.joined_at_m.x(), 9.1);
  ASSERT_FALSE(plan.path_m.empty());
  EXPECT_LT((plan.path_m.front() - kOut).norm(), 0.2);
  EXPECT_EQ(plan.path_m.back(), kHome);
  EXPECT_EQ(plan.goal_m, kHome);
  // through the cut the way it came (its trail poses), and never backwards
  for (std::size_t i = 1; i < plan.path_m.size(); ++i) {
    EXPECT_LE(plan.path_m[i].x(), plan.path_m[i - 1].x() + 0.15);
    if (plan.path_m[i].x() < plan.joined_at_m.x()) {
      EXPECT_EQ(plan.path_m[i].y(), kHome.y());
    }
  }
}

TEST_F(PlanHome, HomeInACrowdOfParkedRobotsIsReachedByTheTrail) {
  // As in the start room at the end of mapping: robots parked 1 m apart all over it, whose
  // bodies the lasers saw. On the map every gap between them is closed, and home is a pocket
  // between four of them that nothing reaches.
  OccupancyGrid g = room_and_corridor();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) body(g, {0.7 + i, 0.7 + j}, 0.25);
  const Eigen::Vector2d home(1.2, 2.2);
  HomeTrail came;  // out between the rows, along the corridor
  for (double x = home.x(); x <= kOut.x() + 1e-9; x += 0.05) came.record({x, home.y()});
  const PlanningView view = build_planning_view(g, p);
  ASSERT_FALSE(view.squeezed.is_free(view.squeezed.cell_at({1.7, 2.2})));
  ASSERT_FALSE(astar(view.squeezed, view.squeezed.cell_at(kOut), view.squeezed.cell_at(home), 5));

  const HomePlan plan = plan_home(view, kOut, home, came);
  ASSERT_EQ(plan.route, HomeRoute::kTrailJoined);
  EXPECT_GT(plan.joined_at_m.x(), 3.9);  // where the crowd's bodies close the way on the map
  EXPECT_LT(plan.joined_at_m.x(), 5.5);
  EXPECT_EQ(plan.path_m.back(), home);
  EXPECT_EQ(plan.goal_m, home);
}

TEST_F(PlanHome, ARobotBoxedInOnTheOwnMapTakesTheTrailFromWhereItIs) {
  OccupancyGrid g = room_and_corridor();
  // teammates' bodies fused round it: not even its own neighbourhood is free
  fill(g, 138, 160, 16, 28, OccupancyGrid::kOccupied);
  const PlanningView view = build_planning_view(g, p);
  const HomePlan plan = plan_home(view, kOut, kHome, trail);
  ASSERT_EQ(plan.route, HomeRoute::kTrail);
  EXPECT_EQ(plan.path_m, trail.way_back());
  EXPECT_EQ(plan.goal_m, kHome);
}

TEST_F(PlanHome, WithNoPlanAndNoTrailThereIsNoWay) {
  OccupancyGrid g = room_and_corridor();
  fill(g, 80, 82, 16, 28, OccupancyGrid::kOccupied);
  const PlanningView view = build_planning_view(g, p);
  const HomePlan plan = plan_home(view, kOut, kHome, HomeTrail{});
  EXPECT_EQ(plan.route, HomeRoute::kNone);
  EXPECT_TRUE(plan.path_m.empty());
}

}  // namespace
}  // namespace centibots::mapping
