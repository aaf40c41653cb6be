// Laser, camera, odometry, OOI placement.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace centibots::world {
namespace {

TEST(WorldSensors, LaserSeesTheRoomWalls) {
  // 10 m x 6 m room; inner faces at x = 0.05 / 9.95 and y = 0.05 / 5.95.
  auto w = test::make_world(test::box_grid(200, 120));
  RobotTypeConfig type = pioneer2();
  type.laser.range_noise_sigma_m = 0.0;
  type.laser.max_range_m = 20.0;
  type.laser.beam_count = 361;
  type.laser.fov_rad = 2.0 * M_PI;
  ASSERT_TRUE(w->add_robot(1, type, {4.0, 3.0, 0.0}));
  w->step();
  const LaserScan* scan = w->latest_laser(1);
  ASSERT_NE(scan, nullptr);
  ASSERT_EQ(scan->ranges_m.size(), 361U);
  for (std::size_t i = 0; i < scan->ranges_m.size(); ++i) {
    const double a = scan->pose.yaw_rad + scan->angle_min_rad + i * scan->angle_increment_rad;
    const double c = std::cos(a);
    const double s = std::sin(a);
    double expect = 1e9;
    if (c > 1e-9) expect = std::min(expect, (9.95 - scan->pose.x_m) / c);
    if (c < -1e-9) expect = std::min(expect, (0.05 - scan->pose.x_m) / c);
    if (s > 1e-9) expect = std::min(expect, (5.95 - scan->pose.y_m) / s);
    if (s < -1e-9) expect = std::min(expect, (0.05 - scan->pose.y_m) / s);
    EXPECT_NEAR(scan->ranges_m[i], expect, 1e-4) << "beam " << i;
  }
  // Amigobots carry no laser.
  ASSERT_TRUE(w->add_robot(2, amigobot(), {2.0, 2.0, 0.0}));
  w->step();
  EXPECT_EQ(w->latest_laser(2), nullptr);
}

TEST(WorldSensors, CameraNeedsRangeFieldOfViewAndLineOfSight) {
  OccupancyGrid g = test::box_grid(200, 200);
  test::add_wall_x(g, 100, 0, 120);  // wall at x = 5.0 m, up to y = 6.05 m
  WorldConfig c = test::quiet_config();
  c.ooi.enabled = true;
  c.ooi.x_m = 7.0;
  c.ooi.y_m = 3.0;
  auto w = test::make_world(g, c);
  ASSERT_TRUE(w->add_robot(1, amigobot(), {8.0, 3.0, M_PI}));  // 1 m, facing it
  ASSERT_TRUE(w->add_robot(2, amigobot(), {8.0, 3.5, 0.0}));   // facing away
  ASSERT_TRUE(w->add_robot(3, amigobot(), {9.5, 8.0, 0.0}));   // too far (5.6 m)
  ASSERT_TRUE(w->add_robot(4, amigobot(), {3.0, 3.0, 0.0}));   // 4 m, behind the wall
  w->step();
  ASSERT_TRUE(w->ooi().has_value());
  const auto seen = [&](RobotId id) {
    const CameraFrame* f = w->latest_camera(id);
    return f && !f->detections.empty() && f->detections[0].is_ooi;
  };
  EXPECT_TRUE(seen(1));
  EXPECT_NEAR(w->latest_camera(1)->detections[0].range_m, 1.0, 1e-9);
  EXPECT_NEAR(w->latest_camera(1)->detections[0].bearing_rad, 0.0, 1e-9);
  EXPECT_FALSE(seen(2));
  EXPECT_FALSE(seen(3));
  EXPECT_FALSE(seen(4));
}

TEST(WorldSensors, OdometryIsExactWithoutNoiseAndDriftsWithIt) {
  auto w = test::make_world(test::box_grid(300, 300));
  RobotTypeConfig noisy = amigobot();
  noisy.odometry.distance_sigma_per_m = 0.1;
  noisy.odometry.yaw_sigma_per_rad = 0.1;
  ASSERT_TRUE(w->add_robot(1, amigobot(), {3.0, 3.0, 0.0}));
  ASSERT_TRUE(w->add_robot(2, noisy, {7.0, 7.0, 0.0}));
  w->set_velocity(1, {0.4, 0.3});
  w->set_velocity(2, {0.4, 0.3});
  w->step_for(20.0);
  const auto a = *w->robot(1);
  EXPECT_NEAR(a.odometry_pose.x_m, a.pose.x_m, 1e-9);
  EXPECT_NEAR(a.odometry_pose.y_m, a.pose.y_m, 1e-9);
  const auto b = *w->robot(2);
  EXPECT_GT((b.odometry_pose.position() - b.pose.position()).norm(), 1e-6);
}

TEST(WorldSensors, RandomOoiIsInReachableFreeSpace) {
  OccupancyGrid g = test::box_grid(200, 200);
  // A closed-off room in the corner: never reachable from the command center.
  for (int x = 120; x < 200; ++x) g.set({x, 120}, OccupancyGrid::kOccupied);
  test::add_wall_x(g, 120, 120, 199);
  WorldConfig c;
  c.command_center_x_m = 2.0;
  c.command_center_y_m = 2.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto w = test::make_world(g, c, seed);
    const auto ooi = w->ooi();
    ASSERT_TRUE(ooi);
    EXPECT_FALSE(w->walls().disc_overlaps_wall(ooi->position_m, c.ooi.clearance_m));
    EXPECT_FALSE(ooi->position_m.x() > 6.0 && ooi->position_m.y() > 6.0);
  }
}

TEST(WorldSensors, IntrudersMoveAndStayInFreeSpace) {
  WorldConfig c = test::quiet_config();
  c.intruders.count = 3;
  auto w = test::make_world(test::box_grid(200, 200), c);
  const std::vector<Target> start(w->targets().begin(), w->targets().end());
  ASSERT_EQ(start.size(), 3U);
  for (int k = 0; k < 200; ++k) {
    w->step();
    for (const Target& t : w->targets()) ASSERT_FALSE(w->walls().blocked_at(t.position_m));
  }
  EXPECT_NE(w->targets()[0].position_m, start[0].position_m);
}

}  // namespace
}  // namespace centibots::world
