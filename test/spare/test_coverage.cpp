// Camera coverage counts the floor a robot of the configured radius can reach.
#include <gtest/gtest.h>

#include "centibots/spare/coverage.hpp"
#include "test_helpers.hpp"

namespace centibots::spare {
namespace {

TEST(Coverage, OpenFloorCountsWhole) {
  const OccupancyGrid g = test::box(10.0, 6.0);
  const std::vector<Eigen::Vector2d> views = {{3.0, 3.0}, {7.0, 3.0}};
  const Coverage plain = camera_coverage(g, views, 5.0, Eigen::Vector2d(3.0, 3.0));
  const Coverage robot = camera_coverage(g, views, 5.0, Eigen::Vector2d(3.0, 3.0), 0.2);
  EXPECT_GE(static_cast<double>(robot.reachable_cells), 0.99 * static_cast<double>(plain.reachable_cells));
  EXPECT_LE(robot.reachable_cells, plain.reachable_cells);
  EXPECT_GT(robot.fraction(), 0.98);
}

TEST(Coverage, GapsNarrowerThanTheRobotAreNotFloor) {
  OccupancyGrid g = test::box(10.0, 6.0);
  test::fill(g, 6.0, 0.0, 10.2, 6.2, OccupancyGrid::kOccupied);  // a thick wall...
  test::fill(g, 6.0, 5.0, 9.5, 5.2, OccupancyGrid::kFree);       // ...with a 0.2 m slot
  const std::vector<Eigen::Vector2d> views = {{2.0, 1.0}};
  const Coverage plain = camera_coverage(g, views, 5.0, Eigen::Vector2d(2.0, 1.0));
  const Coverage robot = camera_coverage(g, views, 5.0, Eigen::Vector2d(2.0, 1.0), 0.2);
  // The slot (0.2 m wide, the robot is 0.4 m across) is free but out of the robot's reach.
  EXPECT_LT(robot.reachable_cells + 50, plain.reachable_cells);  // the slot has ~70 cells
  EXPECT_GE(robot.fraction(), plain.fraction());
  EXPECT_LE(robot.seen_cells, robot.reachable_cells);
}

TEST(Coverage, StartInsideAnObstacleGivesNothing) {
  const OccupancyGrid g = test::box(4.0, 4.0);
  const Coverage c = camera_coverage(g, {{2.0, 2.0}}, 5.0, Eigen::Vector2d(0.0, 0.0), 0.2);
  EXPECT_EQ(c.reachable_cells, 0U);
  EXPECT_EQ(c.fraction(), 0.0);
}

}  // namespace
}  // namespace centibots::spare
