// A*: a path exists iff start and goal are connected; the path is collision-free (every
// cell and every waypoint segment on free cells); never shorter than the straight line.
#include <gtest/gtest.h>

#include "centibots/common/inflation.hpp"
#include "centibots/robot/path_planner.hpp"
#include "fakes.hpp"

namespace centibots::robot {
namespace {

TEST(PathPlanner, FindsPathThroughDoorAndItIsCollisionFree) {
  const PathPlanner p(inflate_obstacles(test::room(true), 0.2));
  const Eigen::Vector2d a(2.0, 1.5), b(8.0, 4.5);
  const auto r = p.plan(a, b);
  ASSERT_TRUE(r.has_value());
  for (const auto& c : r->cells_m) EXPECT_TRUE(p.grid().is_free(p.grid().cell_at(c)));
  Eigen::Vector2d prev = r->cells_m.front();
  for (const auto& w : r->waypoints_m) {
    EXPECT_TRUE(p.line_of_sight(p.grid().cell_at(prev), p.grid().cell_at(w)));
    prev = w;
  }
  EXPECT_GE(r->length_m + 0.2, (b - a).norm());  // within a cell of snapping
  EXPECT_LT((r->waypoints_m.back() - b).norm(), 0.2);
}

TEST(PathPlanner, NoPathWhenDisconnected) {
  const PathPlanner p(inflate_obstacles(test::room(false), 0.2));
  const auto r = p.plan({2.0, 3.0}, {8.0, 3.0});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, PlanErrorCode::kNoPath);
  EXPECT_EQ(p.failures(), 1U);
}

TEST(PathPlanner, StraightLineInOpenRoomIsOneWaypoint) {
  const PathPlanner p(inflate_obstacles(test::room(true), 0.2));
  const auto r = p.plan({1.0, 1.0}, {4.0, 5.0});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->waypoints_m.size(), 1U);
  EXPECT_GE(r->length_m + 0.15, std::hypot(3.0, 4.0));
}

TEST(PathPlanner, BlockedGoalAndCancel) {
  const PathPlanner p(inflate_obstacles(test::room(true), 0.2), 0.2);
  const auto blocked = p.plan({2.0, 2.0}, {5.0, 1.0});  // deep inside the wall's inflation
  ASSERT_FALSE(blocked.has_value());
  EXPECT_EQ(blocked.error().code, PlanErrorCode::kGoalBlocked);
  PlanStop stop;
  stop.cancel = [] { return true; };
  const auto c = p.plan({1.0, 1.0}, {8.0, 5.0}, stop);
  if (!c) {  // small searches may finish before the first cancel check
    EXPECT_EQ(c.error().code, PlanErrorCode::kCancelled);
  }
}

TEST(PathPlanner, RandomPairsAgreeWithConnectivity) {
  const PathPlanner p(inflate_obstacles(test::room(false), 0.2));
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d a(1.0 + 0.19 * i, 1.0 + 0.2 * i), b(i % 2 == 0 ? 8.5 : 3.5, 5.0 - 0.2 * i);
    const bool same_side = (a.x() < 5.0) == (b.x() < 5.0);
    EXPECT_EQ(p.plan(a, b).has_value(), same_side) << i;
  }
}

TEST(PathPlanner, KeepsClearOfObstaclesItWasToldAboutAndOnlyForThatPlan) {
  const PathPlanner p(inflate_obstacles(test::room(true), 0.2));
  const Eigen::Vector2d a(1.0, 1.0), b(4.0, 5.0);
  // A body squarely on the straight line: the plan bends around it, every cell outside it.
  const PlanObstacle body{{2.5, 3.0}, 0.6};
  const auto around = p.plan(a, b, {body});
  ASSERT_TRUE(around.has_value());
  for (const auto& c : around->cells_m) EXPECT_GT((c - body.center_m).norm(), body.radius_m - 0.1);
  Eigen::Vector2d prev = around->cells_m.front();
  for (const auto& w : around->waypoints_m) {  // waypoint segments keep clear too
    for (double t = 0.0; t <= 1.0; t += 0.02)
      EXPECT_GT((prev + t * (w - prev) - body.center_m).norm(), body.radius_m - 0.15);
    prev = w;
  }
  const auto straight = p.plan(a, b);  // the next plan without it goes straight again
  ASSERT_TRUE(straight.has_value());
  EXPECT_GT(around->length_m, straight->length_m);
  EXPECT_EQ(straight->waypoints_m.size(), 1U);
}

TEST(PathPlanner, AnObstacleOverTheGoalIsIgnored) {
  const PathPlanner p(inflate_obstacles(test::room(true), 0.2));
  const auto r = p.plan({1.0, 1.0}, {4.0, 5.0}, {PlanObstacle{{4.0, 5.0}, 0.6}});
  ASSERT_TRUE(r.has_value());
  EXPECT_LT((r->waypoints_m.back() - Eigen::Vector2d(4.0, 5.0)).norm(), 0.2);
}

}  // namespace
}  // namespace centibots::robot

namespace centibots::robot {
namespace {

TEST(PathPlanner, WallSideSpotIsTheNearestFreeCellAgainstAWall) {
  const PathPlanner p(inflate_obstacles(test::room(true), 0.2));
  // 0.8 m from the wall at x = 5 m (the inflated wall ends about 0.3 m from it).
  const Eigen::Vector2d near_wall(4.2, 1.5);
  const auto spot = p.wall_side_spot(near_wall, 1.0);
  ASSERT_TRUE(spot.has_value());
  EXPECT_LE((*spot - near_wall).norm(), 1.0 + 1e-9);
  EXPECT_GT(spot->x(), near_wall.x());  // toward the wall, not away from it
  const auto c = p.grid().cell_at(*spot);
  EXPECT_TRUE(p.grid().is_free(c));
  const bool touches = !p.grid().is_free({c.x + 1, c.y}) || !p.grid().is_free({c.x - 1, c.y}) ||
                       !p.grid().is_free({c.x, c.y + 1}) || !p.grid().is_free({c.x, c.y - 1});
  EXPECT_TRUE(touches);
  // In the middle of the open half-room no wall is within 1 m: nowhere to park.
  EXPECT_FALSE(p.wall_side_spot({2.5, 3.0}, 1.0).has_value());
}

}  // namespace
}  // namespace centibots::robot
