// A*: a path exists iff start and goal are connected; the path is collision-free (every
// cell and every waypoint segment on free cells); never shorter than the straight line.
#include <gtest/gtest.h>

#include <random>

#include "centibots/common/inflation.hpp"
#include "centibots/common/wall_distance.hpp"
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

namespace centibots::robot {
namespace {

/// Rooms with pillars, a door and a diagonal wall: wall corners at every angle to cut.
OccupancyGrid cluttered_room() {
  OccupancyGrid g = test::room(true);
  for (const CellIndex c : {CellIndex{20, 20}, CellIndex{21, 20}, CellIndex{30, 40}, CellIndex{70, 15},
                            CellIndex{71, 16}, CellIndex{80, 40}, CellIndex{80, 41}, CellIndex{81, 41}})
    g.set(c, OccupancyGrid::kOccupied);
  for (int k = 0; k < 12; ++k) g.set({60 + k, 30 + k / 2}, OccupancyGrid::kOccupied);
  return g;
}

TEST(PathPlanner, EveryPlannedSegmentKeepsTheBodyRadiusFromTheWalls) {
  // The twin plans on walls inflated by the body radius plus kPlanningMarginM (0.14 + 0.06):
  // the waypoint polyline the follower drives, not only the cells, must keep the body off
  // every wall square. Random pairs between free cells, so that some shortcut passes each
  // wall corner at every angle.
  constexpr double kBody = 0.14;
  const OccupancyGrid raw = cluttered_room();
  const PathPlanner p(inflate_obstacles(raw, kBody + 0.06));
  std::vector<CellIndex> free;
  for (int y = 0; y < raw.height(); ++y)
    for (int x = 0; x < raw.width(); ++x)
      if (p.grid().is_free({x, y})) free.push_back({x, y});
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
  int planned = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d a = p.grid().cell_center(free[pick(rng)]);
    const Eigen::Vector2d b = p.grid().cell_center(free[pick(rng)]);
    const auto r = p.plan(a, b);
    if (!r) continue;
    ++planned;
    Eigen::Vector2d prev = r->cells_m.front();
    for (const auto& w : r->waypoints_m) {
      for (double t = 0.0; t <= 1.0; t += 0.005)
        ASSERT_GE(wall_distance_m(raw, prev + t * (w - prev), 4), kBody)
            << "pair " << i << " segment " << prev.transpose() << " -> " << w.transpose();
      prev = w;
    }
  }
  EXPECT_GT(planned, 250);
}

}  // namespace
}  // namespace centibots::robot

namespace centibots::robot {
namespace {

/// An L of corridors 2 m wide at 0.1 m: along y in [1, 3] m from x = 1 to 9 m, then up along
/// x in [7, 9] m to y = 9 m; walls everywhere else.
OccupancyGrid l_corridor() {
  OccupancyGrid g(100, 100, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if ((y >= 10 && y < 30 && x >= 10 && x < 90) || (x >= 70 && x < 90 && y >= 10 && y < 90))
        g.set({x, y}, OccupancyGrid::kFree);
  return g;
}

TEST(PathPlanner, ACornerWithRoomIsRoundedIntoAnArcThatKeepsItsRoom) {
  // String pulling alone turns 90 degrees at one waypoint hugging the inner corner, where the
  // follower brakes to ~0.1 m/s. With 2 m of corridor there is room for an arc: every
  // waypoint then turns the path by at most 20 degrees (the follower's points of a curve),
  // each chord keeps the arc's room, and the path stays no longer than the cell path.
  const OccupancyGrid raw = l_corridor();
  const PathPlanner p(inflate_obstacles(raw, 0.2));
  const auto r = p.plan({2.0, 2.0}, {8.0, 8.0});
  ASSERT_TRUE(r.has_value());
  ASSERT_GT(r->waypoints_m.size(), 3U);
  std::vector<Eigen::Vector2d> pts{r->cells_m.front()};
  pts.insert(pts.end(), r->waypoints_m.begin(), r->waypoints_m.end());
  double polyline_m = 0.0, turned_rad = 0.0;
  for (std::size_t j = 1; j < pts.size(); ++j) {
    polyline_m += (pts[j] - pts[j - 1]).norm();
    if (j + 1 == pts.size()) break;
    const Eigen::Vector2d in = pts[j] - pts[j - 1], out = pts[j + 1] - pts[j];
    const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
    EXPECT_LE(turn, 20.0 * M_PI / 180.0) << "waypoint " << j - 1;
    turned_rad += turn;
    // A chord of the arc (a turning waypoint) keeps the arc's room; every point is safe.
    for (double t = 0.0; t <= 1.0; t += 0.01)
      EXPECT_GE(p.point_room_m(pts[j] + t * out), (turn > 1e-6 ? PathPlanner::kArcRoomCells : 1.0) * 0.1 - 1e-9);
  }
  EXPECT_NEAR(turned_rad, 0.5 * M_PI, 0.15);  // the ends are cell centres, not on the axes
  EXPECT_LE(polyline_m, r->length_m + 1e-9);
}

TEST(PathPlanner, ACornerWithoutRoomStaysACorner) {
  // A corridor just wide enough for the body: no arc of useful radius fits, the corner stays
  // (as the cell path turns it: sharp turns, more than 20 degrees each, that add up to it).
  OccupancyGrid raw(100, 100, 0.1, Eigen::Vector2d::Zero(), OccupancyGrid::kOccupied);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if ((y >= 10 && y < 16 && x >= 10 && x < 76) || (x >= 70 && x < 76 && y >= 10 && y < 90))
        raw.set({x, y}, OccupancyGrid::kFree);
  const PathPlanner p(inflate_obstacles(raw, 0.2));
  const auto r = p.plan({2.0, 1.3}, {7.3, 8.0});
  ASSERT_TRUE(r.has_value());
  Eigen::Vector2d prev = r->cells_m.front();
  double sharp_rad = 0.0;
  for (std::size_t j = 0; j + 1 < r->waypoints_m.size(); ++j) {
    const Eigen::Vector2d in = r->waypoints_m[j] - prev, out = r->waypoints_m[j + 1] - r->waypoints_m[j];
    const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
    if (turn > 20.0 * M_PI / 180.0) sharp_rad += turn;
    prev = r->waypoints_m[j];
  }
  EXPECT_GT(sharp_rad, 0.5 * M_PI - 0.15);
}

}  // namespace
}  // namespace centibots::robot
